#include "core/transferfunction.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "core/error.h"
#include "core/gl/glcontext.h"
#include "core/gl/gltexture.h"
#include "core/strutil.h"

namespace lucent {

TransferFunction::TransferFunction()
    : keys_{{0.0f, glm::vec4(0.0f)}, {1.0f, glm::vec4(1.0f)}} {}

TransferFunction::TransferFunction(std::vector<TFKey> keys) { setKeys(std::move(keys)); }
TransferFunction::~TransferFunction() {
    // Not deleted under another context, where the name may belong to someone else.
    if (texture_ && texture_.use_count() == 1 && textureContext_ != GLContext::currentSerial())
        texture_->abandon();
}
TransferFunction::TransferFunction(const TransferFunction& o) : keys_(o.keys_) {}
TransferFunction& TransferFunction::operator=(const TransferFunction& o) {
    if (this != &o) {
        keys_ = o.keys_;
        if (texture_ && texture_.use_count() == 1 && textureContext_ != GLContext::currentSerial())
            texture_->abandon();
        texture_.reset();
    }
    return *this;
}

void TransferFunction::setKeys(std::vector<TFKey> keys) {
    if (keys.empty()) throw ValueError("a transfer function needs at least one key");
    for (auto& k : keys) {
        if (!std::isfinite(k.x) || k.x < 0.0f || k.x > 1.0f)
            throw ValueError("transfer function key position " + formatFloat(k.x) +
                             " is outside [0,1]");
        for (int i = 0; i < 4; ++i)
            if (!std::isfinite(k.rgba[i]) || k.rgba[i] < 0.0f || k.rgba[i] > 1.0f)
                throw ValueError("transfer function key at " + formatFloat(k.x) +
                                 " has a color/opacity outside [0,1]");
    }
    std::stable_sort(keys.begin(), keys.end(), [](auto& a, auto& b) { return a.x < b.x; });
    keys_ = std::move(keys);
    if (texture_ && texture_.use_count() == 1 && textureContext_ != GLContext::currentSerial())
        texture_->abandon();
    texture_.reset();
}

glm::dvec4 TransferFunction::sample(double x) const {
    if (x <= keys_.front().x) return glm::dvec4(keys_.front().rgba);
    if (x >= keys_.back().x) return glm::dvec4(keys_.back().rgba);
    auto it = std::upper_bound(keys_.begin(), keys_.end(), x,
                               [](double v, const TFKey& k) { return v < k.x; });
    const TFKey& b = *it;
    const TFKey& a = *(it - 1);
    double span = double(b.x) - double(a.x);
    if (span <= 0.0) return glm::dvec4(b.rgba);
    double t = (x - a.x) / span;
    return glm::dvec4(a.rgba) * (1.0 - t) + glm::dvec4(b.rgba) * t;
}

const Texture1D& TransferFunction::texture(int resolution) const {
    if (texture_ && textureContext_ != GLContext::currentSerial()) {
        texture_->abandon();
        texture_.reset();
    }
    if (!texture_ || texture_->width() != resolution) {
        std::vector<float> lut(static_cast<std::size_t>(resolution) * 4);
        for (int i = 0; i < resolution; ++i) {
            // Texel centres sit at (i + 0.5) / resolution, where the shader samples them.
            glm::dvec4 c = sample((i + 0.5) / resolution);
            for (int k = 0; k < 4; ++k) lut[std::size_t(i) * 4 + k] = static_cast<float>(c[k]);
        }
        auto tex = std::make_shared<Texture1D>(resolution, GL_RGBA32F);
        tex->upload(GL_RGBA, GL_FLOAT, lut.data());
        texture_ = std::move(tex);
        textureContext_ = GLContext::currentSerial();
    }
    return *texture_;
}

std::string transferFunctionToString(const TransferFunction& tf) {
    std::vector<std::string> parts;
    for (auto& k : tf.keys()) parts.push_back(formatFloat(k.x) + " " + formatVec(k.rgba));
    return join(parts, "; ");
}

TransferFunction transferFunctionFromString(const std::string& s) {
    std::vector<TFKey> keys;
    for (auto& part : split(s, ';')) {
        if (trim(part).empty()) continue;
        auto v = parseFloats(part, 5, "transfer function key");
        keys.push_back({v[0], {v[1], v[2], v[3], v[4]}});
    }
    return TransferFunction(std::move(keys));
}

namespace {

TransferFunction readVoreenTfi(const std::string& path) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
        throw Error(path + ":" + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr());
    const tinyxml2::XMLElement* root = doc.RootElement();
    const tinyxml2::XMLElement* tf = root;
    // Voreen wraps the function in <VoreenData><TransFuncIntensity>; accept either.
    if (tf && std::string(tf->Name()) != "TransFuncIntensity")
        tf = tf->FirstChildElement("TransFuncIntensity");
    if (!tf) throw Error(path + ": no <TransFuncIntensity> element (not a Voreen 1D .tfi file)");
    double d0 = 0.0, d1 = 1.0;
    if (auto* dom = tf->FirstChildElement("domain")) {
        d0 = dom->DoubleAttribute("x", 0.0);
        d1 = dom->DoubleAttribute("y", 1.0);
    }
    if (!(d1 > d0)) throw Error(path + ":" + std::to_string(tf->GetLineNum()) + ": empty domain");
    const tinyxml2::XMLElement* keysEl = tf->FirstChildElement("Keys");
    if (!keysEl) throw Error(path + ":" + std::to_string(tf->GetLineNum()) + ": no <Keys>");
    std::vector<TFKey> keys;
    auto color = [&](const tinyxml2::XMLElement* c, int line) {
        if (!c) throw Error(path + ":" + std::to_string(line) + ": key without <colorL>");
        // Voreen stores 8-bit channels.
        return glm::vec4(c->FloatAttribute("r"), c->FloatAttribute("g"), c->FloatAttribute("b"),
                         c->FloatAttribute("a")) / 255.0f;
    };
    for (auto* k = keysEl->FirstChildElement("key"); k; k = k->NextSiblingElement("key")) {
        int line = k->GetLineNum();
        auto* in = k->FirstChildElement("intensity");
        if (!in) throw Error(path + ":" + std::to_string(line) + ": key without <intensity>");
        double x = (in->DoubleAttribute("value") - d0) / (d1 - d0);
        if (!(x >= 0.0 && x <= 1.0)) continue;  // outside the domain: no effect on [0,1]
        glm::vec4 left = glm::clamp(color(k->FirstChildElement("colorL"), line), 0.0f, 1.0f);
        keys.push_back({float(x), left});
        auto* split = k->FirstChildElement("split");
        if (split && split->BoolAttribute("value")) {
            glm::vec4 right = glm::clamp(color(k->FirstChildElement("colorR"), line), 0.0f, 1.0f);
            keys.push_back({float(x), right});
        }
    }
    if (keys.empty()) throw Error(path + ": the transfer function has no keys inside its domain");
    try {
        return TransferFunction(std::move(keys));
    } catch (const ValueError& e) {  // e.g. a channel given as "nan"
        throw Error(path + ": " + e.what());
    }
}

TransferFunction readLucentTf(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open transfer function file");
    std::vector<TFKey> keys;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        for (auto& part : split(line, ';')) {
            if (trim(part).empty()) continue;
            try {
                auto v = parseFloats(part, 5, "key 'x r g b a'");
                keys.push_back({v[0], {v[1], v[2], v[3], v[4]}});
            } catch (const ValueError& e) {
                throw Error(path + ":" + std::to_string(lineNo) + ": " + e.what());
            }
        }
    }
    try {
        return TransferFunction(std::move(keys));
    } catch (const ValueError& e) {
        throw Error(path + ": " + e.what());
    }
}

}  // namespace

TransferFunction readTransferFunction(const std::string& path) {
    std::string ext = toLower(std::filesystem::path(path).extension().string());
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": transfer function file not found");
    // A FIFO or a device would block or never end; no transfer function needs megabytes.
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": not a regular file");
    auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxTransferFunctionFileBytes)
        throw Error(path + ": transfer function file of " + std::to_string(size) +
                    " bytes is larger than the limit of " + std::to_string(kMaxTransferFunctionFileBytes));
    if (ext == ".tfi") return readVoreenTfi(path);
    return readLucentTf(path);
}

}  // namespace lucent
