#include "processors/transferfunctionsource.h"

namespace lucent {

TransferFunctionSource::TransferFunctionSource()
    : keys("keys", "Keys", "Inline keys 'x r g b a; ...', used when file is empty",
           TransferFunction({{0.0f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}})),
      file("file", "File", "Lucent .tf or Voreen .tfi file; replaces keys when set", "",
           FileProperty::Mode::Open, "Transfer functions (*.tf *.tfi)") {
    addPort(tf);
    addProperty(keys);
    addProperty(file);
}

void TransferFunctionSource::process(ProcessContext&) {
    if (!file.get().empty())
        tf.setData(std::make_shared<TransferFunction>(readTransferFunction(file.resolved().string())));
    else
        tf.setData(std::make_shared<TransferFunction>(keys.get()));
}

}  // namespace lucent
