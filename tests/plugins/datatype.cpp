// A plugin that brings its own port data type and two processors exchanging it.
#include <memory>
#include <vector>

#include "core/plugin.h"
#include "core/processor.h"
#include "core/properties.h"

namespace histogramplugin {
struct Histogram {
    std::vector<double> bins;
};
}  // namespace histogramplugin

namespace lucent {
template <> struct PortTraits<histogramplugin::Histogram> {
    static constexpr const char* name = "Histogram";
    static constexpr const char* color = "#2ecc71";
};
}  // namespace lucent

namespace {
using histogramplugin::Histogram;

class HistogramSource : public lucent::Processor {
    LUCENT_PROCESSOR(HistogramSource, "HistogramSource", "Test", "emits bins")
public:
    HistogramSource() {
        addPort(out);
        addProperty(bins);
    }
    void process(lucent::ProcessContext&) override {
        auto h = std::make_shared<Histogram>();
        for (int i = 0; i < bins.get(); ++i) h->bins.push_back(i + 1);
        out.setData(h);
    }
    lucent::Outport<Histogram> out{"out", "bins"};
    lucent::IntProperty bins{"bins", "Bins", "bin count", 4, 1, 100};
};

class HistogramSum : public lucent::Processor {
    LUCENT_PROCESSOR(HistogramSum, "HistogramSum", "Test", "sums bins into its property")
public:
    HistogramSum() {
        addPort(in);
        addProperty(total);
    }
    bool isSink() const override { return true; }
    void process(lucent::ProcessContext&) override {
        double s = 0.0;
        for (double b : in.data()->bins) s += b;
        total.set(std::to_string(static_cast<long long>(s)));
        setValid();  // setting our own property must not make us run again
    }
    lucent::Inport<Histogram> in{"in", "bins"};
    lucent::StringProperty total{"total", "Total", "sum of the bins", "",
                                 lucent::InvalidationLevel::Valid};
};

void registerPlugin(lucent::PluginContext& c) {
    c.processors().add<HistogramSource>();
    c.processors().add<HistogramSum>();
}
}  // namespace

LUCENT_PLUGIN("datatype", "1", "a plugin-defined port type", registerPlugin)
