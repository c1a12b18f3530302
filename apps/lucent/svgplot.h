#pragma once
// A small SVG scatter plot with logarithmic axes, for `lucent sweep` (error against time).
// Self-contained on purpose: the CLI takes no plotting dependency for one chart.
#include <string>
#include <vector>

namespace lucent::cli {

struct PlotPoint {
    double x = 0.0;
    double y = 0.0;
    std::string label;
};

struct PlotSeries {
    std::string name;  // shown in the legend when the plot has more than one series
    std::vector<PlotPoint> points;
};

struct LogLogPlot {
    std::string title;
    std::string subtitle;  // one smaller line under the title (settings of the run)
    std::string xLabel;
    std::string yLabel;
    std::vector<PlotSeries> series;
    int width = 720;
    int height = 480;

    /// The whole SVG document. Points with a non-finite or non-positive coordinate cannot sit
    /// on a log axis: they are drawn on the axis floor (a hollow marker) so they stay visible.
    std::string render() const;
};

/// Escapes &, <, >, " and ' for SVG text and attribute values.
std::string svgEscape(const std::string& s);

}  // namespace lucent::cli
