#include "core/colorbleedingdata.h"

#include "core/gl/glprogram.h"

namespace lucent {

void bindColorBleeding(Program&, const ColorBleedingData& data) {
    if (data.clusterIds) data.clusterIds->bind(6);
    if (data.environment) data.environment->bind(7);
}

}  // namespace lucent
