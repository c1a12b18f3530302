// A plugin built with another compiler (ABI tag).
#include "core/plugin.h"

extern "C" __attribute__((visibility("default"))) const LucentPluginDescriptor*
lucent_plugin_descriptor() {
    static const LucentPluginDescriptor d{LUCENT_PLUGIN_ABI_VERSION, "msvc-crt", "badtag", "1",
                                          "wrong tag", nullptr};
    return &d;
}
