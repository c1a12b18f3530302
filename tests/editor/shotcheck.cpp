// Screenshot checker for the editor's end-to-end test:
//   lucent_editor_shotcheck IMAGE NAME X Y W H [NAME X Y W H ...]
// Each named region must not be uniform: enough distinct colors and luminance spread.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include <QGuiApplication>
#include <QImage>

int main(int argc, char** argv) {
    if (argc < 7 || (argc - 2) % 5 != 0) {
        std::fprintf(stderr, "usage: %s IMAGE NAME X Y W H [NAME X Y W H ...]\n", argv[0]);
        return 2;
    }
    QImage image(QString::fromLocal8Bit(argv[1]));
    if (image.isNull()) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 2;
    }
    image = image.convertToFormat(QImage::Format_RGB32);
    int failures = 0;
    for (int a = 2; a + 4 < argc; a += 5) {
        const char* name = argv[a];
        QRect r(std::atoi(argv[a + 1]), std::atoi(argv[a + 2]), std::atoi(argv[a + 3]),
                std::atoi(argv[a + 4]));
        r = r.intersected(image.rect());
        if (r.width() < 8 || r.height() < 8) {
            std::printf("%s: region outside the %dx%d image\n", name, image.width(), image.height());
            ++failures;
            continue;
        }
        std::set<QRgb> colors;
        double sum = 0, sum2 = 0;
        for (int y = r.top(); y <= r.bottom(); ++y)
            for (int x = r.left(); x <= r.right(); ++x) {
                QRgb c = image.pixel(x, y);
                colors.insert(c);
                double l = 0.2126 * qRed(c) + 0.7152 * qGreen(c) + 0.0722 * qBlue(c);
                sum += l;
                sum2 += l * l;
            }
        double n = double(r.width()) * r.height();
        double mean = sum / n;
        double stddev = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
        bool ok = colors.size() >= 32 && stddev >= 3.0;
        std::printf("%s: %dx%d at %d,%d: %zu colors, luminance mean %.1f stddev %.1f: %s\n", name,
                    r.width(), r.height(), r.x(), r.y(), colors.size(), mean, stddev,
                    ok ? "ok" : "UNIFORM");
        if (!ok) ++failures;
    }
    return failures ? 1 : 0;
}
