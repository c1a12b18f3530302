#pragma once
namespace lucent {
class ProcessorRegistry;
/// Registers every built-in processor type.
void registerBuiltinProcessors(ProcessorRegistry& registry);
}  // namespace lucent
