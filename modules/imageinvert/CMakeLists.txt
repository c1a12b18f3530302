lucent_add_plugin(imageinvert SOURCES imageinvert.cpp SHADER_DIR shaders)
