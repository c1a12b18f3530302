// A plugin whose registration fails half way.
#include <stdexcept>

#include "core/plugin.h"

namespace {
class Half : public lucent::Processor {
    LUCENT_PROCESSOR(Half, "HalfRegistered", "Test", "never visible")
public:
    void process(lucent::ProcessContext&) override {}
};
void registerPlugin(lucent::PluginContext& c) {
    c.processors().add<Half>();
    throw std::runtime_error("the plugin's data files are missing");
}
}  // namespace

LUCENT_PLUGIN("throwing", "1", "fails", registerPlugin)
