# An out-of-tree plugin, built the way a researcher would: against an installed Lucent.
cmake_minimum_required(VERSION 3.25)
project(LucentGammaPlugin CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Lucent REQUIRED)
lucent_add_plugin(gamma SOURCES gamma.cpp SHADER_DIR shaders)
