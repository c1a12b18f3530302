#pragma once
#ifndef VALUE
#define VALUE 0.25
#endif
float featureValue() { return float(VALUE); }
