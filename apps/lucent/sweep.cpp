// lucent sweep: renders every combination of varied properties, times each, compares each
// with a reference and plots error against run time (docs/sweep.md).
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <set>

#include "apps/lucent/cli.h"
#include "apps/lucent/frames.h"
#include "apps/lucent/svgplot.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/fileutil.h"
#include "core/image/imageio.h"
#include "core/image/metrics.h"
#include "core/json.h"
#include "core/networkxml.h"
#include "core/properties.h"
#include "core/strutil.h"

namespace lucent::cli {

namespace fs = std::filesystem;

namespace {

const char* kSweepHelp =
    "usage: lucent sweep (NETWORK.xml | SWEEP.xml) [options]\n"
    "\n"
    "Renders every combination of the --vary lists, times each configuration, compares its\n"
    "images with a reference and writes DIR/sweep.csv, DIR/sweep.svg (RMSE against median\n"
    "frame time, log axes), every image with its error heat map and DIR/reference/.\n"
    "A SWEEP.xml (<LucentSweep>) names the network and the lists; options override it.\n"
    "\n"
    "options:\n"
    "  --vary PROC.PROP=V1,V2,...  values to sweep (repeatable; the product is rendered).\n"
    "                              A leading '|' separates by '|' instead of ',' for values\n"
    "                              with commas: --vary 'tf.keys=|0 0 0 0 0; 1 1 1 1 1|...'\n"
    "  --reference cpu|NET.xml     cpu (default): the network with every Raycaster replaced\n"
    "                              by ReferenceRaycaster; or the images of another network\n"
    "  --frames N                  timed frames per configuration, median reported (default 5)\n"
    "  --size WxH                  image size (default: the network's)\n"
    "  --gl osmesa|egl             headless GL backend (default: osmesa)\n"
    "  --out DIR                   output folder (default: ./sweep-<network or sweep file name>)\n"
    "  --json                      print one JSON object with the rows instead of the table\n"
    "  --plugin-dir DIR            also load plugins from DIR (repeatable)\n"
    "\n"
    "Timing: each frame invalidates the processors that own a camera (what a camera move\n"
    "re-runs) and evaluates up to the sinks' inputs, so file writing is not timed. The\n"
    "timed frames of up to 8 configurations at a time alternate, so that their ratios hold\n"
    "on a busy machine.\n";

constexpr int kMaxConfigs = 10000;
constexpr int kMaxFrames = 100000;
/// Configurations whose timed frames alternate (the networks of one batch are held at once).
constexpr std::size_t kInterleavedConfigs = 8;

std::string format(const char* fmt, double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// ---------------------------------------------------------------------------------------
// Sweep files. The CLI links no XML library of its own (tinyxml2 is private to the core),
// and a sweep file is two element types with attributes, so a small reader that keeps line
// numbers for the messages is enough.

struct XmlElement {
    std::string name;
    int line = 0;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<XmlElement> children;

    const std::string* attribute(const std::string& n) const {
        for (auto& [k, v] : attributes)
            if (k == n) return &v;
        return nullptr;
    }
};

class XmlReader {
public:
    XmlReader(const std::string& text, std::string file) : s_(text), file_(std::move(file)) {}

    XmlElement document() {
        skipMisc();
        if (at("<!DOCTYPE")) fail("DOCTYPE is not supported");
        if (!at("<")) fail("no root element");
        XmlElement root = element();
        skipMisc();
        if (i_ < s_.size()) fail("content after the root element");
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& msg) {
        throw Error(file_ + ":" + std::to_string(line_) + ": malformed XML: " + msg);
    }
    bool at(const char* lit) const { return s_.compare(i_, std::strlen(lit), lit) == 0; }
    void advance(std::size_t n = 1) {
        for (std::size_t k = 0; k < n && i_ < s_.size(); ++k, ++i_)
            if (s_[i_] == '\n') ++line_;
    }
    void skipSpace() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) advance();
    }
    void skipPast(const char* end, const char* what) {
        auto pos = s_.find(end, i_);
        if (pos == std::string::npos) fail(std::string("unterminated ") + what);
        advance(pos + std::strlen(end) - i_);
    }
    /// Whitespace, comments and processing instructions (the XML declaration).
    void skipMisc() {
        for (;;) {
            skipSpace();
            if (at("<!--")) skipPast("-->", "comment");
            else if (at("<?")) skipPast("?>", "processing instruction");
            else return;
        }
    }
    std::string name() {
        std::size_t start = i_;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) ||
                                  s_[i_] == '_' || s_[i_] == '-' || s_[i_] == ':' || s_[i_] == '.'))
            advance();
        if (start == i_) fail("expected a name");
        return s_.substr(start, i_ - start);
    }
    std::string unescape(const std::string& raw) {
        std::string out;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] != '&') {
                out += raw[k];
                continue;
            }
            auto semi = raw.find(';', k);
            if (semi == std::string::npos) fail("unterminated entity");
            std::string ent = raw.substr(k + 1, semi - k - 1);
            if (ent == "amp") out += '&';
            else if (ent == "lt") out += '<';
            else if (ent == "gt") out += '>';
            else if (ent == "quot") out += '"';
            else if (ent == "apos") out += '\'';
            else if (ent.size() > 1 && ent[0] == '#') {
                long code = ent[1] == 'x' ? std::strtol(ent.c_str() + 2, nullptr, 16)
                                          : std::strtol(ent.c_str() + 1, nullptr, 10);
                if (code <= 0 || code > 127) fail("only ASCII character references are supported");
                out += static_cast<char>(code);
            } else fail("unknown entity '&" + ent + ";'");
            k = semi;
        }
        return out;
    }
    XmlElement element() {
        XmlElement e;
        e.line = line_;
        advance();  // '<'
        e.name = name();
        for (;;) {
            skipSpace();
            if (at("/>")) {
                advance(2);
                return e;
            }
            if (at(">")) {
                advance();
                break;
            }
            std::string key = name();
            skipSpace();
            if (!at("=")) fail("attribute '" + key + "' has no value");
            advance();
            skipSpace();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("attribute '" + key + "' is not quoted");
            char q = s_[i_];
            advance();
            auto end = s_.find(q, i_);
            if (end == std::string::npos) fail("unterminated value of attribute '" + key + "'");
            std::string raw = s_.substr(i_, end - i_);
            advance(end + 1 - i_);
            if (e.attribute(key)) fail("attribute '" + key + "' given twice");
            e.attributes.emplace_back(key, unescape(raw));
        }
        for (;;) {
            skipMisc();
            if (i_ >= s_.size()) fail("<" + e.name + "> is not closed");
            if (at("</")) {
                advance(2);
                std::string closing = name();
                if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
                skipSpace();
                if (!at(">")) fail("expected '>'");
                advance();
                return e;
            }
            if (at("<![CDATA[")) fail("CDATA is not supported");
            if (at("<")) {
                e.children.push_back(element());
                continue;
            }
            fail("unexpected text in <" + e.name + ">");
        }
    }

    const std::string& s_;
    std::string file_;
    std::size_t i_ = 0;
    int line_ = 1;
};

/// The root element's name, or "" when the text does not start like XML.
std::string rootElementName(const std::string& text) {
    std::size_t i = 0;
    for (;;) {
        i = text.find('<', i);
        if (i == std::string::npos) return {};
        if (text.compare(i, 4, "<!--") == 0) {
            i = text.find("-->", i);
            if (i == std::string::npos) return {};
        } else if (text.compare(i, 2, "<?") == 0) {
            i = text.find("?>", i);
            if (i == std::string::npos) return {};
        } else {
            std::size_t j = i + 1;
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
                ++j;
            return text.substr(i + 1, j - i - 1);
        }
    }
}

// ---------------------------------------------------------------------------------------

struct SweepFile {
    fs::path network;
    std::string networkOrigin;
    std::optional<std::string> reference;  // "cpu" or a path resolved against the sweep file
    std::optional<int> frames;
    std::optional<glm::ivec2> size;
    std::vector<Vary> varies;
};

SweepFile readSweepFile(const fs::path& file, const std::string& text) {
    std::string f = file.string();
    XmlElement root = XmlReader(text, f).document();
    auto at = [&](const XmlElement& e) { return f + ":" + std::to_string(e.line); };
    if (root.name != "LucentSweep")
        throw Error(at(root) + ": root element must be <LucentSweep>, found <" + root.name + ">");
    SweepFile s;
    const std::string* version = root.attribute("version");
    if (!version) throw Error(at(root) + ": <LucentSweep> lacks attribute 'version'");
    if (*version != "1")
        throw Error(at(root) + ": sweep file version '" + *version + "' is not supported (this Lucent reads 1)");
    for (auto& [k, v] : root.attributes) {
        if (k == "version") continue;
        if (k == "network") {
            fs::path p = v;
            s.network = p.is_absolute() ? p : file.parent_path() / p;
            s.networkOrigin = at(root);
        } else if (k == "reference") {
            if (v == "cpu") s.reference = v;
            else {
                fs::path p = v;
                s.reference = (p.is_absolute() ? p : file.parent_path() / p).string();
            }
        } else if (k == "frames") {
            try {
                long long n = parseInt(v, "attribute 'frames'");
                if (n < 1 || n > kMaxFrames) throw ValueError("attribute 'frames': " + v + " is out of range 1.." + std::to_string(kMaxFrames));
                s.frames = int(n);
            } catch (const ValueError& e) {
                throw Error(at(root) + ": " + e.what());
            }
        } else if (k == "size") {
            try {
                s.size = parseSize(v);
            } catch (const UsageError&) {
                throw Error(at(root) + ": attribute 'size': '" + v + "' is not WxH (e.g. 256x256, at most 16384)");
            }
        } else {
            throw Error(at(root) + ": unknown attribute '" + k +
                        "' of <LucentSweep> (allowed: version, network, reference, frames, size)");
        }
    }
    if (s.network.empty()) throw Error(at(root) + ": <LucentSweep> lacks attribute 'network'");
    for (auto& c : root.children) {
        if (c.name != "Vary")
            throw Error(at(c) + ": unknown element <" + c.name + "> (allowed: Vary)");
        const std::string* prop = c.attribute("property");
        const std::string* values = c.attribute("values");
        if (!prop) throw Error(at(c) + ": <Vary> lacks attribute 'property'");
        if (!values) throw Error(at(c) + ": <Vary> lacks attribute 'values'");
        for (auto& [k, v] : c.attributes)
            if (k != "property" && k != "values")
                throw Error(at(c) + ": unknown attribute '" + k + "' of <Vary> (allowed: property, values)");
        for (auto& v : s.varies)
            if (v.path == *prop) throw Error(at(c) + ": '" + *prop + "' is varied twice");
        s.varies.push_back(makeVary(*prop, *values, at(c)));
    }
    return s;
}

// ---------------------------------------------------------------------------------------

/// Filesystem-safe text: letters, digits, '.', '+' and '-' survive, runs of anything else
/// become one '-'.
std::string slug(const std::string& s, std::size_t maxLen) {
    std::string out;
    for (char c : s) {
        bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-';
        if (keep) out += c;
        else if (!out.empty() && out.back() != '-') out += '-';
    }
    while (!out.empty() && out.back() == '-') out.pop_back();
    if (out.size() > maxLen) out.resize(maxLen);
    while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
    // "." and ".." are no folder names of ours.
    if (out.empty() || out.find_first_not_of('.') == std::string::npos) out = "v";
    return out;
}

/// The network with every Raycaster replaced by a ReferenceRaycaster of the same name, with
/// the property values (by id) and the connections and links of the original. What the
/// reference lacks (a property id, a port such as a precomputed-gradient input) it does
/// not need, and is left out.
std::unique_ptr<Network> makeReferenceNetwork(const Network& src, const ProcessorRegistry& registry) {
    auto ref = std::make_unique<Network>();
    ref->setFilePath(src.filePath());
    ref->setImageSize(src.imageSize());
    std::set<std::string> replaced;
    for (auto& p : src.processors()) {
        bool swap = p->info().type == "Raycaster" || p->info().type == "RayTracer";
        auto created = registry.create(swap ? "ReferenceRaycaster" : p->info().type);
        Processor& q = ref->addProcessor(std::move(created), p->name());
        if (swap) replaced.insert(p->name());
        q.setSourceLine(p->sourceLine());
        q.metaData() = p->metaData();
        for (auto* prop : p->properties()) {
            Property* target = q.property(prop->id());
            if (!target) continue;
            try {
                target->fromString(prop->toString());
            } catch (const Error& e) {
                throw Error("the CPU reference of " + p->label() + ": " + e.what());
            }
        }
    }
    for (auto& c : src.connections()) {
        Processor* from = ref->processor(c.from->processor()->name());
        Processor* to = ref->processor(c.to->processor()->name());
        OutportBase* out = from->outport(c.from->name());
        InportBase* in = to->inport(c.to->name());
        if (!out || !in) {
            if (replaced.count(from->name()) || replaced.count(to->name())) continue;
            throw Error("the CPU reference cannot re-make the connection '" + c.from->path() +
                        "' -> '" + c.to->path() + "'");
        }
        try {
            ref->connect(*out, *in);
        } catch (const Error& e) {
            throw Error(std::string("the CPU reference: ") + e.what());
        }
    }
    for (auto& l : src.links()) {
        Processor* pa = ref->processor(l.a->processor()->name());
        Processor* pb = ref->processor(l.b->processor()->name());
        Property* a = pa->property(l.a->id());
        Property* b = pb->property(l.b->id());
        if (!a || !b) continue;
        try {
            ref->link(*a, *b);
        } catch (const Error& e) {
            throw Error(std::string("the CPU reference: ") + e.what());
        }
    }
    return ref;
}

void createFolder(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create folder '" + dir.string() + "': " + ec.message());
}

/// Image files by their path relative to the folder they were written to.
std::map<std::string, fs::path> imagesByName(const std::vector<fs::path>& outputs, const fs::path& dir) {
    std::map<std::string, fs::path> out;
    for (auto& o : outputs) {
        fs::path rel = o.lexically_relative(dir);
        std::string key = rel.empty() || rel.string().rfind("..", 0) == 0 ? o.filename().string()
                                                                           : rel.generic_string();
        out[key] = o;
    }
    return out;
}

std::string problemsText(const Network& net, const std::vector<NetworkProblem>& problems) {
    std::string s;
    for (auto& p : problems) {
        if (!s.empty()) s += "; ";
        s += net.filePath().string() + ":" + std::to_string(p.processor ? p.processor->sourceLine() : 0) +
             ": " + p.message;
    }
    return s;
}

struct Config {
    std::string id;
    std::vector<std::string> values;  // one per Vary
    std::string referenceKey;         // the values the reference depends on
};

struct Row {
    const Config* config = nullptr;
    std::string image;        // name of the image file, relative to the config's folder
    fs::path imagePath, referencePath;
    double medianMs = std::nan("");
    double gpuMs = std::nan("");
    ImageMetrics m;
    bool compared = false;
    std::string error;
};

struct Reference {
    fs::path dir;
    std::map<std::string, fs::path> images;
};

bool progressWanted() { return ::isatty(STDERR_FILENO) == 1; }

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

}  // namespace

int sweepCommand(Args& args) {
    std::string input;
    std::vector<Vary> cliVaries;
    std::optional<std::string> reference;
    std::optional<int> frames;
    std::optional<glm::ivec2> size;
    GLBackend backend = GLBackend::OSMesa;
    fs::path outDir;
    bool json = false;
    std::vector<fs::path> pluginDirs;

    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << kSweepHelp;
            return 0;
        } else if (args.flag("--vary")) cliVaries.push_back(parseVaryOption(args.value("--vary")));
        else if (args.flag("--reference")) {
            std::string r = args.value("--reference");
            if (r.empty()) throw UsageError("--reference needs 'cpu' or a network file");
            reference = r;
        } else if (args.flag("--frames")) frames = parsePositiveInt(args.value("--frames"), "--frames", kMaxFrames);
        else if (args.flag("--size")) size = parseSize(args.value("--size"));
        else if (args.flag("--gl")) backend = parseGLOption(args.value("--gl"));
        else if (args.flag("--out")) {
            outDir = args.value("--out");
            if (outDir.empty()) throw UsageError("--out needs a folder");
        } else if (args.toggle("--json")) json = true;
        else if (args.flag("--plugin-dir")) pluginDirs.emplace_back(args.value("--plugin-dir"));
        else if (args.peek().rfind("-", 0) == 0 && args.peek() != "-") args.unknown();
        else if (input.empty()) input = args.positional();
        else args.unknown();
    }
    if (input.empty()) throw UsageError("missing NETWORK or SWEEP file");

    // A sweep file or a network: the root element decides.
    fs::path networkPath = input;
    std::string networkOrigin;  // "sweep.xml:1" when the network path came from a sweep file
    std::vector<Vary> varies;
    std::string stem = fs::path(input).stem().string();
    {
        std::string text;
        try {
            text = readFile(input);
        } catch (const Error&) {
            // loadNetwork below reports the missing file in its usual words.
        }
        if (rootElementName(text) == "LucentSweep") {
            SweepFile sf = readSweepFile(input, text);
            networkPath = sf.network;
            networkOrigin = sf.networkOrigin;
            varies = sf.varies;
            if (!reference) reference = sf.reference;
            if (!frames) frames = sf.frames;
            if (!size) size = sf.size;
        }
    }
    // Options override the file: a --vary of a property the file varies replaces its list.
    for (auto& v : cliVaries) {
        auto same = std::find_if(varies.begin(), varies.end(), [&](const Vary& w) { return w.path == v.path; });
        if (same != varies.end() && !same->origin.empty()) *same = v;
        else if (same != varies.end()) throw UsageError("--vary: '" + v.path + "' is varied twice");
        else varies.push_back(v);
    }
    if (varies.empty())
        throw UsageError("nothing to vary: give --vary PROC.PROP=V1,V2,... or a sweep file with <Vary>");
    std::string referenceSpec = reference.value_or("cpu");
    int frameCount = frames.value_or(5);
    if (outDir.empty()) outDir = fs::path("sweep-" + stem);
    outDir = fs::absolute(outDir);

    Runtime rt;
    rt.loadPlugins(pluginDirs);

    auto load = [&](const fs::path& p) {
        try {
            return loadNetwork(p, rt.registry);
        } catch (const Error& e) {
            if (networkOrigin.empty() || p != networkPath) throw;
            throw Error(networkOrigin + ": network '" + p.string() + "': " + e.what());
        }
    };

    // Check every property and value before rendering anything.
    auto base = load(networkPath);
    std::map<std::string, int> idUses;
    std::vector<bool> quality;
    for (auto& v : varies) {
        Property& prop = checkVary(*base, v);
        quality.push_back(prop.isQualityKnob());
        ++idUses[prop.id()];
    }
    long long combos = 1;
    for (auto& v : varies) {
        combos *= static_cast<long long>(v.values.size());
        if (combos > kMaxConfigs)
            throw UsageError("the sweep has more than " + std::to_string(kMaxConfigs) + " configurations");
    }

    bool cpuReference = referenceSpec == "cpu";
    if (cpuReference) {
        if (!rt.registry.has("ReferenceRaycaster"))
            throw Error("the CPU reference needs the ReferenceRaycaster processor, which this "
                        "build does not register (or give --reference NETWORK.xml)");
        bool hasRaycaster = std::any_of(base->processors().begin(), base->processors().end(),
                                        [](auto& p) {
                                            return p->info().type == "Raycaster" ||
                                                   p->info().type == "RayTracer";
                                        });
        if (!hasRaycaster)
            throw Error("the CPU reference replaces Raycaster processors, and " +
                        networkPath.string() + " has none (give --reference NETWORK.xml)");
    }

    // The configurations: the cartesian product, the last --vary changing fastest.
    std::vector<Config> configs;
    std::set<std::string> ids = {"reference"};
    std::vector<std::size_t> idx(varies.size(), 0);
    for (long long n = 0; n < combos; ++n) {
        Config c;
        std::string id;
        for (std::size_t k = 0; k < varies.size(); ++k) {
            const std::string& val = varies[k].values[idx[k]];
            c.values.push_back(val);
            std::string path = varies[k].path;
            std::string prop = path.substr(path.find('.') + 1);
            std::string name = idUses[prop] > 1 ? path : prop;
            if (!id.empty()) id += "_";
            id += slug(name, 40) + "-" + slug(val, 40);
            if (!quality[k]) c.referenceKey += path + "=" + val + "\n";
        }
        std::string unique = id;
        for (int suffix = 2; ids.count(unique); ++suffix) unique = id + "-" + std::to_string(suffix);
        ids.insert(unique);
        c.id = unique;
        configs.push_back(std::move(c));
        for (std::size_t k = varies.size(); k-- > 0;) {
            if (++idx[k] < varies[k].values.size()) break;
            idx[k] = 0;
        }
    }

    createFolder(outDir);
    rt.startGL(backend);
    bool progress = progressWanted();
    std::vector<std::string> errors;

    auto apply = [&](Network& net, const Config& c, bool referenceOnly) {
        for (std::size_t k = 0; k < varies.size(); ++k)
            if (!referenceOnly || !quality[k]) net.findProperty(varies[k].path).fromString(c.values[k]);
        if (size) net.setImageSize(*size);
    };

    // References, keyed by the values they depend on (one for a file reference).
    std::map<std::string, Reference> references;
    std::set<std::string> refKeys;
    for (auto& c : configs) refKeys.insert(cpuReference ? c.referenceKey : std::string());
    auto renderReference = [&](const Config& c) -> const Reference& {
        std::string key = cpuReference ? c.referenceKey : std::string();
        auto it = references.find(key);
        if (it != references.end()) return it->second;
        Reference ref;
        ref.dir = outDir / "reference";
        // Several references (varied values that change the image) each get a sub-folder.
        if (refKeys.size() > 1) {
            std::string sub;
            for (std::size_t k = 0; k < varies.size(); ++k)
                if (!quality[k]) sub += (sub.empty() ? "" : "_") + slug(varies[k].path.substr(varies[k].path.find('.') + 1), 40) + "-" + slug(c.values[k], 40);
            ref.dir /= sub;
        }
        createFolder(ref.dir);
        std::unique_ptr<Network> net;
        if (cpuReference) {
            auto original = load(networkPath);
            apply(*original, c, true);
            net = makeReferenceNetwork(*original, rt.registry);
        } else {
            net = loadNetwork(referenceSpec, rt.registry);
            if (size) net->setImageSize(*size);
        }
        net->setOutputDirectory(ref.dir);
        auto problems = net->validate();
        if (!problems.empty()) throw Error("the reference network is not valid: " + problemsText(*net, problems));
        if (progress) std::cerr << "lucent sweep: rendering the reference in " << ref.dir.string() << "\n";
        Evaluator ev(*net, rt.gl.get(), rt.shaders.get());
        EvaluationReport rep = ev.evaluate();
        if (!rep.ok()) throw Error("the reference failed: " + join(rep.errors, "; "));
        if (rep.outputs.empty()) throw Error("the reference network wrote no image (it needs an ImageWriter)");
        ref.images = imagesByName(rep.outputs, ref.dir);
        return references.emplace(key, std::move(ref)).first->second;
    };

    // The configurations are set up and run once (their images) in batches of
    // kInterleavedConfigs; then the timed frames of a batch go round its configurations in
    // turn, as `lucent bench --vary` does, so that load from elsewhere on the machine falls
    // on all of them alike. A batch bounds the networks held at once.
    struct Live {
        const Config* config = nullptr;
        const Reference* reference = nullptr;
        fs::path dir;
        std::unique_ptr<Network> net;
        std::unique_ptr<Evaluator> ev;
        FramePlan plan;
        std::vector<fs::path> outputs;
        std::vector<double> wall, gpu;
        std::string error;  // set up, first run or timed frame failed
    };
    std::vector<Row> rows;
    for (std::size_t batch = 0; batch < configs.size(); batch += kInterleavedConfigs) {
        const std::size_t end = std::min(configs.size(), batch + kInterleavedConfigs);
        std::vector<Live> live(end - batch);
        for (std::size_t ci = batch; ci < end; ++ci) {
            Live& l = live[ci - batch];
            const Config& c = configs[ci];
            l.config = &c;
            l.reference = &renderReference(c);
            if (progress)
                std::cerr << "lucent sweep: [" << ci + 1 << "/" << configs.size() << "] " << c.id << "\n";
            l.dir = outDir / c.id;
            createFolder(l.dir);
            l.net = load(networkPath);
            apply(*l.net, c, false);
            l.net->setOutputDirectory(l.dir);
            auto problems = l.net->validate();
            if (!problems.empty()) {
                l.error = problemsText(*l.net, problems);
                continue;
            }
            l.ev = std::make_unique<Evaluator>(*l.net, rt.gl.get(), rt.shaders.get());
            EvaluationReport first = l.ev->evaluate();
            if (!first.ok()) {
                l.error = join(first.errors, "; ");
                continue;
            }
            l.outputs = first.outputs;
            // Timed frames: what a camera move re-runs, up to the sinks' inputs (no file
            // writing).
            l.plan = planFrames(*l.net, *l.ev);
        }
        for (int f = 0; f < frameCount; ++f)
            for (Live& l : live) {
                if (!l.error.empty()) continue;
                for (auto* p : l.plan.moving) p->invalidate(InvalidationLevel::InvalidResult);
                EvaluationReport rep = l.ev->evaluate(l.plan.targets);
                if (!rep.ok()) {
                    l.error = "timed frame: " + join(rep.errors, "; ");
                    continue;
                }
                l.wall.push_back(rep.wallMs);
                if (auto gpu = rep.gpuMs()) l.gpu.push_back(*gpu);
            }

        for (Live& l : live) {
            const Config& c = *l.config;
            auto fail = [&](const std::string& msg) {
                Row r;
                r.config = &c;
                r.error = msg;
                rows.push_back(r);
                errors.push_back(c.id + ": " + msg);
            };
            if (!l.error.empty()) {
                fail(l.error);
                continue;
            }
            auto images = imagesByName(l.outputs, l.dir);
            if (images.empty()) {
                fail("wrote no image (the network needs an ImageWriter)");
                continue;
            }
            const Reference& ref = *l.reference;
            for (auto& [name, path] : images) {
                Row r;
                r.config = &c;
                r.image = name;
                r.imagePath = path;
                r.medianMs = median(l.wall);
                r.gpuMs = median(l.gpu);
                auto match = ref.images.find(name);
                if (match == ref.images.end()) {
                    std::vector<std::string> names;
                    for (auto& [n, p] : ref.images) names.push_back(n);
                    r.error = "no reference image '" + name + "' (the reference wrote: " + join(names, ", ") + ")";
                } else {
                    r.referencePath = match->second;
                    try {
                        r.m = compareImages(readImage(path), readImage(match->second));
                        r.compared = true;
                    } catch (const Error& e) {
                        r.error = name + " vs the reference: " + e.what();
                    }
                }
                if (!r.error.empty()) errors.push_back(c.id + ": " + r.error);
                rows.push_back(r);
            }
        }
    }

    // Heat maps on one scale, the sweep's largest error, so they can be compared by eye.
    double scale = 0.0;
    for (auto& r : rows)
        if (r.compared && std::isfinite(r.m.maxAbs)) scale = std::max(scale, r.m.maxAbs);
    for (auto& r : rows) {
        if (!r.compared) continue;
        fs::path heat = r.imagePath.parent_path() / (r.imagePath.stem().string() + "-error.png");
        writeImage(heat, errorHeatmap(readImage(r.imagePath), readImage(r.referencePath), scale));
    }

    bool multiImage = false;
    for (auto& r : rows)
        if (!r.image.empty() && r.image != rows.front().image) multiImage = true;
    auto metric = [](const Row& r, double v) { return r.compared ? v : std::nan(""); };

    // sweep.csv
    std::string csv = "config,median_ms,gpu_ms,rmse,psnr,ssim,max_abs,nan_pixels";
    if (multiImage) csv += ",image";
    for (auto& v : varies) csv += "," + csvField(v.path);
    csv += "\n";
    for (auto& r : rows) {
        csv += csvField(r.config->id) + "," + format("%.4f", r.medianMs) + "," + format("%.4f", r.gpuMs) +
               "," + format("%.6g", metric(r, r.m.rmse)) + "," + format("%.4f", metric(r, r.m.psnr)) +
               "," + format("%.6f", metric(r, r.m.ssim)) + "," + format("%.6g", metric(r, r.m.maxAbs)) +
               "," + (r.compared ? std::to_string(r.m.nanPixels) : std::string("nan"));
        if (multiImage) csv += "," + csvField(r.image);
        for (auto& val : r.config->values) csv += "," + csvField(val);
        csv += "\n";
    }
    writeFileAtomic(outDir / "sweep.csv", csv);

    // sweep.svg
    LogLogPlot plot;
    glm::ivec2 shown = size.value_or(base->imageSize());
    plot.title = stem + ": error against frame time";
    plot.subtitle = std::to_string(shown.x) + "x" + std::to_string(shown.y) + ", median of " +
                    std::to_string(frameCount) + " frame(s), reference: " +
                    (cpuReference ? "cpu" : fs::path(referenceSpec).filename().string());
    plot.xLabel = "median frame time (ms, log)";
    plot.yLabel = "RMSE against the reference (log)";
    std::map<std::string, std::size_t> seriesOf;
    for (auto& r : rows) {
        if (!r.compared) continue;
        std::string key = multiImage ? r.image : std::string("rmse");
        auto it = seriesOf.find(key);
        if (it == seriesOf.end()) {
            it = seriesOf.emplace(key, plot.series.size()).first;
            plot.series.push_back({key, {}});
        }
        plot.series[it->second].points.push_back({r.medianMs, r.m.rmse, r.config->id});
    }
    writeFileAtomic(outDir / "sweep.svg", plot.render());

    if (json) {
        JsonWriter w;
        w.beginObject();
        w.key("network").value(fs::absolute(networkPath).string());
        w.key("reference").value(cpuReference ? std::string("cpu") : fs::absolute(referenceSpec).string());
        w.key("frames").value(frameCount);
        w.key("size").beginArray().value(shown.x).value(shown.y).endArray();
        w.key("out").value(outDir.string());
        w.key("varied").beginArray();
        for (auto& v : varies) w.value(v.path);
        w.endArray();
        w.key("rows").beginArray();
        for (auto& r : rows) {
            w.beginObject();
            w.key("config").value(r.config->id);
            w.key("image").value(r.image);
            w.key("values").beginObject();
            for (std::size_t k = 0; k < varies.size(); ++k) w.key(varies[k].path).value(r.config->values[k]);
            w.endObject();
            w.key("median_ms").value(r.medianMs);
            w.key("gpu_ms").value(r.gpuMs);
            w.key("rmse").value(metric(r, r.m.rmse));
            w.key("psnr").value(metric(r, r.m.psnr));
            w.key("ssim").value(metric(r, r.m.ssim));
            w.key("max_abs").value(metric(r, r.m.maxAbs));
            if (r.compared) w.key("nan_pixels").value(static_cast<long long>(r.m.nanPixels));
            else w.key("nan_pixels").null();
            if (r.error.empty()) w.key("error").null();
            else w.key("error").value(r.error);
            w.endObject();
        }
        w.endArray();
        w.key("csv").value((outDir / "sweep.csv").string());
        w.key("svg").value((outDir / "sweep.svg").string());
        w.endObject();
        std::cout << w.str() << "\n";
    } else {
        std::vector<std::string> header = {"config"};
        if (multiImage) header.push_back("image");
        for (const char* h : {"median_ms", "gpu_ms", "rmse", "psnr", "ssim", "max_abs", "nan_pixels"})
            header.push_back(h);
        std::vector<std::vector<std::string>> table = {header};
        for (auto& r : rows) {
            std::vector<std::string> line = {r.config->id};
            if (multiImage) line.push_back(r.image);
            line.push_back(format("%.3f", r.medianMs));
            line.push_back(format("%.3f", r.gpuMs));
            line.push_back(format("%.4g", metric(r, r.m.rmse)));
            line.push_back(format("%.2f", metric(r, r.m.psnr)));
            line.push_back(format("%.5f", metric(r, r.m.ssim)));
            line.push_back(format("%.4g", metric(r, r.m.maxAbs)));
            line.push_back(r.compared ? std::to_string(r.m.nanPixels) : "nan");
            table.push_back(line);
        }
        std::vector<std::size_t> widths(header.size(), 0);
        for (auto& line : table)
            for (std::size_t k = 0; k < line.size(); ++k) widths[k] = std::max(widths[k], line[k].size());
        std::size_t textColumns = multiImage ? 2 : 1;  // left-aligned; numbers align right
        for (auto& line : table) {
            std::string out;
            for (std::size_t k = 0; k < line.size(); ++k) {
                std::string pad(widths[k] - line[k].size(), ' ');
                if (k) out += "  ";
                out += k < textColumns ? line[k] + pad : pad + line[k];
            }
            while (!out.empty() && out.back() == ' ') out.pop_back();
            std::cout << out << "\n";
        }
        std::cout << "wrote " << (outDir / "sweep.csv").string() << "\n"
                  << "wrote " << (outDir / "sweep.svg").string() << "\n";
    }
    for (auto& e : errors) std::cerr << "lucent sweep: error: " << e << "\n";
    return errors.empty() ? 0 : 1;
}

}  // namespace lucent::cli
