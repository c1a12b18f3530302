#pragma once
// A CPU image: float channels, rows from the top.
#include <cstddef>
#include <vector>

namespace lucent {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<float> pixels;  // width*height*channels, row-major from the top row

    Image() = default;
    Image(int w, int h, int c = 4)
        : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {}
    float& at(int x, int y, int c) { return pixels[(std::size_t(y) * width + x) * channels + c]; }
    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
};

}  // namespace lucent
