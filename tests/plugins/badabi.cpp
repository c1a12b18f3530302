// A plugin built for another plugin ABI version.
#include "core/plugin.h"

extern "C" __attribute__((visibility("default"))) const LucentPluginDescriptor*
lucent_plugin_descriptor() {
    static const LucentPluginDescriptor d{LUCENT_PLUGIN_ABI_VERSION + 41, LUCENT_ABI_TAG,
                                          "badabi", "1", "wrong ABI", nullptr};
    return &d;
}
