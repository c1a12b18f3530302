#include "processors/builtin.h"

#include "core/registry.h"
#include "processors/colorbleeding.h"
#include "processors/deepshadowmapper.h"
#include "processors/entryexitpoints.h"
#include "processors/gradientprecompute.h"
#include "processors/imagewriter.h"
#include "processors/localhistograms.h"
#include "processors/raycaster.h"
#include "processors/raytracer.h"
#include "processors/referenceraycaster.h"
#include "processors/shadowmapper.h"
#include "processors/shadowvolume.h"
#include "processors/transferfunctionsource.h"
#include "processors/volumesource.h"

namespace lucent {

void registerBuiltinProcessors(ProcessorRegistry& r) {
    r.add<VolumeSource>();
    r.add<TransferFunctionSource>();
    r.add<EntryExitPoints>();
    r.add<Raycaster>();
    r.add<RayTracer>();
    r.add<ReferenceRaycaster>();
    r.add<GradientPrecompute>();
    r.add<DeepShadowMapper>();
    r.add<ShadowMapper>();
    r.add<ShadowVolumeProcessor>();
    r.add<LocalHistograms>();
    r.add<ColorBleeding>();
    r.add<ImageWriter>();
}

}  // namespace lucent
