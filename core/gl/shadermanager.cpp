#include "core/gl/shadermanager.h"

#include "core/paths.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace lucent {

namespace {

bool isIdentifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}

std::string searchedList(const std::vector<fs::path>& paths) {
    std::string s;
    for (const fs::path& p : paths) s += (s.empty() ? "" : ", ") + p.string();
    return s.empty() ? "no search paths" : "searched: " + s;
}

bool readFile(const fs::path& p, std::string& out) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    out = s.str();
    return true;
}

fs::path identity(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(p, ec);
    return ec ? p.lexically_normal() : c;
}

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// "#line L N" for line `line` of source string `number`. The line carries the string too,
// as number * kLineStride + line: Mesa reports syntax errors with the string number of
// #line, but semantic ones (an undeclared name) with string 0, so mapLog decodes the file
// from the line when the string says 0.
constexpr long kLineStride = 100000;
std::string lineDirective(int number, int line) {
    return "#line " + std::to_string(long(number) * kLineStride + line) + " " +
           std::to_string(number) + "\n";
}

// A preprocessor directive: "#" [spaces] word [spaces] rest. Returns false for other lines.
bool directive(const std::string& line, std::string& word, std::string& rest) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#') return false;
    i = line.find_first_not_of(" \t", i + 1);
    if (i == std::string::npos) return false;
    std::size_t j = i;
    while (j < line.size() && (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '_'))
        ++j;
    word = line.substr(i, j - i);
    std::size_t k = line.find_first_not_of(" \t", j);
    rest = k == std::string::npos ? "" : line.substr(k);
    while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.pop_back();
    return true;
}

struct Preprocessor {
    const std::vector<fs::path>& searchPaths;
    std::vector<fs::path> files;  // index: source-string number
    std::vector<fs::path> stack;  // files being expanded, for cycle detection
    std::string out;

    void expand(const fs::path& file, int number) {
        std::string text;
        if (!readFile(file, text)) throw ShaderError("cannot read shader file " + file.string());
        stack.push_back(file);
        std::istringstream in(text);
        std::string line, word, rest;
        for (int lineNo = 1; std::getline(in, line); ++lineNo) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (!directive(line, word, rest)) {
                out += line;
                out += '\n';
                continue;
            }
            // Blank lines in place of dropped directives keep the line numbers right.
            if (word == "version" || (word == "pragma" && rest == "once")) {
                out += '\n';
            } else if (word == "include") {
                include(file, number, lineNo, rest);
            } else {
                out += line;
                out += '\n';
                // GLSL skips the #line directives of a false block but counts its lines:
                // an include inside one would shift every line after it. Restore the
                // count where a block ends or changes branch.
                if (word == "else" || word == "elif" || word == "endif") out += lineDirective(number, lineNo + 1);
            }
        }
        stack.pop_back();
    }

    void include(const fs::path& from, int fromNumber, int lineNo, std::string arg) {
        const std::string where = from.string() + ":" + std::to_string(lineNo) + ": ";
        // A comment may follow the file name: #include "lib/x.glsl"  // why
        if (!arg.empty() && (arg.front() == '"' || arg.front() == '<')) {
            std::size_t close = arg.find(arg.front() == '"' ? '"' : '>', 1);
            if (close != std::string::npos) {
                std::size_t rest = arg.find_first_not_of(" \t", close + 1);
                if (rest != std::string::npos && arg.compare(rest, 2, "//") == 0) arg.erase(close + 1);
            }
        }
        if (arg.size() < 2 || !((arg.front() == '"' && arg.back() == '"') ||
                                (arg.front() == '<' && arg.back() == '>')))
            throw ShaderError(where + "malformed #include " + arg + " (expected \"file\")");
        const std::string name = arg.substr(1, arg.size() - 2);

        fs::path found;
        if (isFile(from.parent_path() / name)) {
            found = from.parent_path() / name;
        } else {
            for (const fs::path& dir : searchPaths) {
                if (isFile(dir / name)) {
                    found = dir / name;
                    break;
                }
            }
        }
        if (found.empty())
            throw ShaderError(where + "cannot find include \"" + name + "\" (looked in " +
                              from.parent_path().string() + ", then " + searchedList(searchPaths) +
                              ")");
        found = identity(found);

        if (std::find(stack.begin(), stack.end(), found) != stack.end()) {
            std::string chain;
            for (const fs::path& p : stack) chain += p.string() + " -> ";
            throw ShaderError(where + "include cycle: " + chain + found.string());
        }
        // Include-once by a guard macro, not by leaving the text out: an include may sit in
        // an #if block that is false, and a later include of the same file must still see
        // its text. The same file keeps its source-string number.
        auto known = std::find(files.begin(), files.end(), found);
        const int number = static_cast<int>(known - files.begin());
        if (known == files.end()) files.push_back(found);
        const std::string guard = "LUCENT_INCLUDED_" + std::to_string(number);
        out += "#ifndef " + guard + "\n#define " + guard + "\n";
        out += lineDirective(number, 1);
        expand(found, number);
        out += "#endif\n";
        out += lineDirective(fromNumber, lineNo + 1);
    }
};

}  // namespace

std::vector<fs::path> defaultShaderPaths() {
    std::vector<fs::path> paths = environmentPathList("LUCENT_SHADER_PATH");
    // An installed Lucent uses its own shaders, wherever the tree was moved; a build tree
    // uses the source tree's, so edits to shaders/ take effect without a rebuild.
    fs::path prefix = installPrefix();
    if (!prefix.empty()) paths.push_back(prefix / "share/lucent/shaders");
    else paths.emplace_back(LUCENT_SOURCE_DIR "/shaders");
    return paths;
}

std::string ProgramSpec::describe() const {
    std::string s;
    auto add = [&](const char* stage, const std::string& file) {
        if (file.empty()) return;
        s += (s.empty() ? "" : ", ") + std::string(stage) + " '" + file + "'";
    };
    add("vertex", vertex);
    add("fragment", fragment);
    add("compute", compute);
    if (s.empty()) s = "no stages";
    if (!defines.empty()) {
        s += ", defines {";
        bool first = true;
        for (const auto& [k, v] : defines) {
            s += (first ? "" : ", ") + k + (v.empty() ? "" : "=" + v);
            first = false;
        }
        s += "}";
    }
    return s;
}

ShaderManager::ShaderManager(std::vector<fs::path> searchPaths)
    : searchPaths_(std::move(searchPaths)) {}

void ShaderManager::addSearchPath(fs::path p) {
    searchPaths_.push_back(std::move(p));
}

fs::path ShaderManager::resolve(const std::string& file) const {
    fs::path p(file);
    if (p.is_absolute()) {
        if (isFile(p)) return identity(p);
    } else {
        for (const fs::path& dir : searchPaths_)
            if (isFile(dir / p)) return identity(dir / p);
    }
    throw ShaderError("cannot find shader '" + file + "' (" + searchedList(searchPaths_) + ")");
}

ShaderManager::Source ShaderManager::preprocessSource(
    const fs::path& file, const std::map<std::string, std::string>& defines) const {
    Preprocessor pp{searchPaths_, {}, {}, {}};
    pp.out = "#version 450 core\n";
    for (const auto& [name, value] : defines) {
        if (!isIdentifier(name))
            throw ShaderError("invalid define name '" + name + "' for " + file.string());
        if (value.find('\n') != std::string::npos)
            throw ShaderError("define " + name + " has a multi-line value");
        pp.out += "#define " + name + (value.empty() ? "" : " " + value) + "\n";
    }
    pp.out += "#line 1 0\n";
    pp.files.push_back(file);
    pp.expand(file, 0);
    return {std::move(pp.out), std::move(pp.files)};
}

std::string ShaderManager::preprocess(const std::string& file,
                                      const std::map<std::string, std::string>& defines) const {
    return preprocessSource(resolve(file), defines).text;
}

std::string ShaderManager::mapLog(const std::string& log, const std::vector<fs::path>& files) {
    // Mesa: "0:12(5): error: ...", the first number being the source string.
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\): (.*)$)");
    std::istringstream in(log);
    std::string line, out;
    std::smatch m;
    while (std::getline(in, line)) {
        if (std::regex_match(line, m, mesa)) {
            std::size_t s = std::stoul(m[1].str());
            unsigned long n = std::stoul(m[2].str());
            if (n >= static_cast<unsigned long>(kLineStride)) {  // see lineDirective
                s = n / kLineStride;
                n %= kLineStride;
            }
            const std::string file = s < files.size() ? files[s].string() : "source " + std::to_string(s);
            line = file + ":" + std::to_string(n) + ": " + m[4].str();
        }
        if (!out.empty()) out += '\n';
        out += line;
    }
    return out;
}

std::shared_ptr<Program> ShaderManager::program(const ProgramSpec& spec) {
    const std::string what = "shader program (" + spec.describe() + ")";
    const bool graphics = !spec.vertex.empty() || !spec.fragment.empty();
    if (graphics && !spec.compute.empty())
        throw ShaderError(what + ": a compute shader cannot be combined with other stages");
    if (spec.compute.empty() && (spec.vertex.empty() || spec.fragment.empty()))
        throw ShaderError(what + ": needs a vertex and a fragment shader, or a compute shader");

    struct Stage {
        GLenum type;
        Source source;
    };
    std::vector<Stage> stages;
    std::uint64_t hash = 0;
    try {
        auto add = [&](GLenum type, const std::string& file) {
            if (file.empty()) return;
            Source src = preprocessSource(resolve(file), spec.defines);
            hash = hash * 1000003u ^ std::hash<std::string>{}(src.text);
            stages.push_back({type, std::move(src)});
        };
        add(GL_VERTEX_SHADER, spec.vertex);
        add(GL_FRAGMENT_SHADER, spec.fragment);
        add(GL_COMPUTE_SHADER, spec.compute);
    } catch (const ShaderError& e) {
        throw ShaderError(what + ": " + e.what());
    }

    std::string key = spec.vertex + '\n' + spec.fragment + '\n' + spec.compute;
    for (const auto& [k, v] : spec.defines) key += '\n' + k + '=' + v;

    std::lock_guard lock(mutex_);
    auto it = cache_.find(key);
    if (it != cache_.end() && it->second.contentHash == hash) return it->second.program;

    std::vector<ShaderStage> glStages;
    for (const Stage& st : stages)
        glStages.push_back({st.type, st.source.text, st.source.files.front().string()});
    std::shared_ptr<Program> prog;
    try {
        prog = std::make_shared<Program>(glStages);
    } catch (const ShaderError& e) {
        for (const Stage& st : stages) {
            if (st.type != e.stage()) continue;
            throw ShaderError(what + ": " + shaderStageName(st.type) + " shader " +
                                  st.source.files.front().string() + " failed to compile:\n" +
                                  mapLog(e.log(), st.source.files),
                              e.log(), e.stage());
        }
        throw ShaderError(what + " failed to link:\n" + e.log(), e.log(), 0);
    }
    cache_[key] = Entry{hash, prog};
    return prog;
}

void ShaderManager::clear() {
    std::lock_guard lock(mutex_);
    cache_.clear();
}

std::size_t ShaderManager::cacheSize() const {
    std::lock_guard lock(mutex_);
    return cache_.size();
}

}  // namespace lucent
