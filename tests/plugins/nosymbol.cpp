// A shared library without Lucent's entry point.
extern "C" int not_a_lucent_plugin() { return 42; }
