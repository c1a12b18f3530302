#include "core/networkxml.h"

#include <algorithm>

#include <tinyxml2.h>

#include <sstream>

#include "core/fileutil.h"
#include "core/strutil.h"

namespace lucent {

std::string NetworkIssue::str() const {
    // Line 0: the problem concerns the file as a whole.
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
}

namespace {
std::string joinIssues(const std::vector<NetworkIssue>& issues) {
    std::string s;
    for (std::size_t i = 0; i < issues.size(); ++i) {
        if (i) s += "\n";
        s += issues[i].str();
    }
    return s;
}

class Parser {
public:
    Parser(const std::string& file, const ProcessorRegistry& reg) : file_(file), registry_(reg) {}

    void issue(int line, std::string msg) { issues_.push_back({file_, line, std::move(msg)}); }

    const char* required(const tinyxml2::XMLElement* e, const char* attr) {
        const char* v = e->Attribute(attr);
        if (!v) issue(e->GetLineNum(), std::string("<") + e->Name() + "> lacks attribute '" + attr + "'");
        return v;
    }

    std::unique_ptr<Network> parse(const std::string& xml) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
            issue(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
            return nullptr;
        }
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (!root || std::string(root->Name()) != "LucentNetwork") {
            issue(root ? root->GetLineNum() : 1,
                  std::string("root element must be <LucentNetwork>, found <") +
                      (root ? root->Name() : "") + ">");
            return nullptr;
        }
        int version = 0;
        if (root->QueryIntAttribute("version", &version) != tinyxml2::XML_SUCCESS) {
            issue(root->GetLineNum(), "<LucentNetwork> lacks an integer 'version' attribute");
            return nullptr;
        }
        if (version < 1 || version > kNetworkFormatVersion) {
            issue(root->GetLineNum(), "network format version " + std::to_string(version) +
                                          " is not supported (this Lucent reads 1.." +
                                          std::to_string(kNetworkFormatVersion) + ")");
            return nullptr;
        }

        auto net = std::make_unique<Network>();
        net->setFilePath(file_);
        for (auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            std::string name = e->Name();
            if (name == "Settings") settings(*net, e);
            else if (name == "Processor") processor(*net, e);
            else if (name == "Connection") connection(*net, e);
            else if (name == "Link") link(*net, e);
            else issue(e->GetLineNum(), "unknown element <" + name + "> (allowed: Settings, "
                                        "Processor, Connection, Link)");
        }
        return net;
    }

    std::vector<NetworkIssue> issues_;

private:
    void settings(Network& net, const tinyxml2::XMLElement* e) {
        for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
            std::string n = a->Name();
            if (n == "imageSize") {
                try {
                    std::vector<std::string> parts;
                    for (auto& t : split(trim(a->Value()), ' '))
                        if (!t.empty()) parts.push_back(t);
                    if (parts.size() != 2)
                        throw ValueError(std::string("setting 'imageSize': expected 'W H', got '") +
                                         a->Value() + "'");
                    long long w = parseInt(parts[0], "setting 'imageSize' width");
                    long long h = parseInt(parts[1], "setting 'imageSize' height");
                    if (w < 1 || h < 1 || w > 16384 || h > 16384)
                        throw ValueError("setting 'imageSize': " + std::to_string(w) + "x" +
                                         std::to_string(h) + " is outside 1x1 .. 16384x16384");
                    net.setImageSize({int(w), int(h)});
                } catch (const Error& err) {
                    issue(e->GetLineNum(), err.what());
                }
            } else {
                issue(e->GetLineNum(), "unknown setting '" + n + "' (allowed: imageSize)");
            }
        }
    }

    void processor(Network& net, const tinyxml2::XMLElement* e) {
        const char* type = required(e, "type");
        const char* name = required(e, "name");
        if (!type || !name) return;
        Processor* p = nullptr;
        try {
            p = &net.addProcessor(registry_.create(type), name);
            p->setSourceLine(e->GetLineNum());
        } catch (const std::exception& err) {  // plugin constructors may throw anything
            issue(e->GetLineNum(), err.what());
            return;
        }
        for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            std::string cn = c->Name();
            if (cn == "Property") {
                const char* id = required(c, "id");
                const char* value = required(c, "value");
                if (!id || !value) continue;
                Property* prop = p->property(id);
                if (!prop) {
                    std::vector<std::string> ids;
                    for (auto* q : p->properties()) ids.push_back(q->id());
                    issue(c->GetLineNum(), p->label() + " has no property '" + id +
                                               "' (properties: " + join(ids, ", ") + ")");
                    continue;
                }
                try {
                    prop->fromString(value);
                } catch (const std::exception& err) {
                    issue(c->GetLineNum(), err.what());
                }
            } else if (cn == "MetaData") {
                // Several <MetaData> merge into one, as they are saved: a key given twice keeps
                // its first place and its last value (what saving would write).
                auto& meta = p->metaData();
                for (auto* a = c->FirstAttribute(); a; a = a->Next()) {
                    auto it = std::find_if(meta.begin(), meta.end(),
                                           [&](const auto& kv) { return kv.first == a->Name(); });
                    if (it != meta.end()) it->second = a->Value();
                    else meta.emplace_back(a->Name(), a->Value());
                }
            } else {
                issue(c->GetLineNum(), "unknown element <" + cn + "> in <Processor> (allowed: "
                                       "Property, MetaData)");
            }
        }
    }

    void connection(Network& net, const tinyxml2::XMLElement* e) {
        const char* from = required(e, "from");
        const char* to = required(e, "to");
        if (!from || !to) return;
        try {
            Port& a = net.findPort(from);
            Port& b = net.findPort(to);
            auto* out = dynamic_cast<OutportBase*>(&a);
            auto* in = dynamic_cast<InportBase*>(&b);
            if (!out) throw Error(std::string("'") + from + "' is not an outport");
            if (!in) throw Error(std::string("'") + to + "' is not an inport");
            net.connect(*out, *in);
        } catch (const Error& err) {
            issue(e->GetLineNum(), err.what());
        }
    }

    void link(Network& net, const tinyxml2::XMLElement* e) {
        const char* a = required(e, "a");
        const char* b = required(e, "b");
        if (!a || !b) return;
        try {
            net.link(net.findProperty(a), net.findProperty(b));
        } catch (const Error& err) {
            issue(e->GetLineNum(), err.what());
        }
    }

    std::string file_;
    const ProcessorRegistry& registry_;
};
}  // namespace

NetworkLoadError::NetworkLoadError(std::vector<NetworkIssue> issues)
    : Error(joinIssues(issues)), issues_(std::move(issues)) {}

std::unique_ptr<Network> parseNetwork(const std::string& xml, const std::string& fileName,
                                      const ProcessorRegistry& registry,
                                      std::vector<NetworkIssue>* issues) {
    Parser parser(fileName, registry);
    auto net = parser.parse(xml);
    if (issues) {
        issues->insert(issues->end(), parser.issues_.begin(), parser.issues_.end());
        return net;
    }
    if (!parser.issues_.empty()) throw NetworkLoadError(parser.issues_);
    return net;
}

std::unique_ptr<Network> loadNetwork(const std::filesystem::path& file,
                                     const ProcessorRegistry& registry,
                                     std::vector<NetworkIssue>* issues) {
    std::string xml;
    try {
        // Refused before reading: a FIFO or a device would block or never end, and a huge file
        // is no network.
        std::error_code ec;
        auto st = std::filesystem::status(file, ec);
        if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
            throw NetworkLoadError({{file.string(), 0, "not a regular file"}});
        auto size = std::filesystem::file_size(file, ec);
        if (!ec && size > kMaxNetworkFileBytes)
            throw NetworkLoadError({{file.string(), 0, "network file of " + std::to_string(size) +
                                                           " bytes is larger than the limit of " +
                                                           std::to_string(kMaxNetworkFileBytes)}});
        xml = readFile(file);
    } catch (const NetworkLoadError& e) {
        if (!issues) throw;
        issues->insert(issues->end(), e.issues().begin(), e.issues().end());
        return nullptr;
    } catch (const Error&) {
        std::error_code ec;
        std::string why = std::filesystem::exists(file, ec) ? "cannot read network file"
                                                            : "network file not found";
        std::vector<NetworkIssue> v{{file.string(), 0, why}};
        if (issues) {
            issues->insert(issues->end(), v.begin(), v.end());
            return nullptr;
        }
        throw NetworkLoadError(v);
    }
    auto net = parseNetwork(xml, file.string(), registry, issues);
    if (net) net->setFilePath(std::filesystem::absolute(file));
    return net;
}

std::string serializeNetwork(const Network& net) {
    tinyxml2::XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
    auto* root = doc.NewElement("LucentNetwork");
    root->SetAttribute("version", kNetworkFormatVersion);
    doc.InsertEndChild(root);
    auto* settings = doc.NewElement("Settings");
    settings->SetAttribute("imageSize", (std::to_string(net.imageSize().x) + " " +
                                         std::to_string(net.imageSize().y)).c_str());
    root->InsertEndChild(settings);
    for (auto& p : net.processors()) {
        auto* pe = doc.NewElement("Processor");
        pe->SetAttribute("type", p->info().type.c_str());
        pe->SetAttribute("name", p->name().c_str());
        for (auto* prop : p->properties()) {
            auto* e = doc.NewElement("Property");
            e->SetAttribute("id", prop->id().c_str());
            e->SetAttribute("value", prop->toString().c_str());
            pe->InsertEndChild(e);
        }
        if (!p->metaData().empty()) {
            auto* m = doc.NewElement("MetaData");
            for (auto& [k, v] : p->metaData()) m->SetAttribute(k.c_str(), v.c_str());
            pe->InsertEndChild(m);
        }
        root->InsertEndChild(pe);
    }
    for (auto& c : net.connections()) {
        auto* e = doc.NewElement("Connection");
        e->SetAttribute("from", c.from->path().c_str());
        e->SetAttribute("to", c.to->path().c_str());
        root->InsertEndChild(e);
    }
    for (auto& l : net.links()) {
        auto* e = doc.NewElement("Link");
        e->SetAttribute("a", l.a->path().c_str());
        e->SetAttribute("b", l.b->path().c_str());
        root->InsertEndChild(e);
    }
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    std::string xml(printer.CStr(), printer.CStrSize() > 0 ? printer.CStrSize() - 1 : 0);
    // tinyxml2 writes a carriage return in an attribute value as is, and XML reads it back as a
    // newline. The document's own line breaks are plain newlines, so every '\r' belongs to a
    // value: write it as a character reference (found by tests/fuzz/fuzz_networkxml).
    std::string out;
    out.reserve(xml.size());
    for (char c : xml) {
        if (c == '\r') out += "&#13;";
        else out += c;
    }
    return out;
}

void saveNetwork(const Network& net, const std::filesystem::path& file) {
    writeFileAtomic(file, serializeNetwork(net));
}

}  // namespace lucent
