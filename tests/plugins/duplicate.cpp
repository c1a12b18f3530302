// A plugin that registers a type name a built-in already uses.
#include "core/plugin.h"

namespace {
class Clash : public lucent::Processor {
    LUCENT_PROCESSOR(Clash, "NumberSource", "Test", "clashes with the test registry")
public:
    void process(lucent::ProcessContext&) override {}
};
void registerPlugin(lucent::PluginContext& c) { c.processors().add<Clash>(); }
}  // namespace

LUCENT_PLUGIN("duplicate", "1", "clashes", registerPlugin)
