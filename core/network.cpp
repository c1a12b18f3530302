#include "core/network.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

Network::Network() = default;

Network::~Network() {
    // Observers (an evaluator, the editor) must not outlive a network they watch, but they may
    // be told the processors go away.
    while (!processors_.empty()) removeProcessor(*processors_.back());
}

namespace {
/// Marks a property as being propagated for the guard's lifetime, exceptions included.
struct PropagationGuard {
    std::vector<Property*>& list;
    Property* p;
    PropagationGuard(std::vector<Property*>& l, Property* prop) : list(l), p(prop) {
        list.push_back(p);
    }
    ~PropagationGuard() {
        auto it = std::find(list.rbegin(), list.rend(), p);
        if (it != list.rend()) list.erase(std::next(it).base());
    }
};
}  // namespace

template <class F> void Network::notify(F&& f) {
    auto obs = observers_;
    for (auto* o : obs) f(*o);
}

namespace {
/// Names appear in paths ("name.port"), in --set and in XML attributes: no '.', no whitespace
/// and no control characters (XML turns a carriage return into a newline on reading, so such a
/// name would not survive a save; found by tests/fuzz/fuzz_networkxml).
bool badNameCharacter(const std::string& name) {
    for (char c : name) {
        auto u = static_cast<unsigned char>(c);
        if (c == '.' || c == ' ' || u < 0x20 || u == 0x7f) return true;
    }
    return false;
}
}  // namespace

Processor& Network::addProcessor(std::unique_ptr<Processor> p, const std::string& name,
                                 std::size_t at) {
    if (!p) throw Error("addProcessor: null processor");
    if (name.empty()) throw Error("a processor needs a name");
    if (badNameCharacter(name))
        throw Error("processor name '" + name + "' must not contain '.' or whitespace");
    if (processor(name))
        throw Error("duplicate processor name '" + name + "' (already used by " +
                    processor(name)->label() + ")");
    p->name_ = name;
    p->network_ = this;
    auto it = processors_.insert(processors_.begin() + std::ptrdiff_t(std::min(at, processors_.size())),
                                 std::move(p));
    Processor& ref = **it;
    notify([&](NetworkObserver& o) { o.processorAdded(ref); });
    return ref;
}

void Network::removeProcessor(Processor& p) {
    auto it = std::find_if(processors_.begin(), processors_.end(),
                           [&](auto& u) { return u.get() == &p; });
    if (it == processors_.end()) throw Error("removeProcessor: '" + p.name() + "' is not in the network");
    for (auto c : std::vector<Connection>(connections_))
        if (c.from->processor() == &p || c.to->processor() == &p) disconnect(*c.from, *c.to);
    for (auto l : std::vector<PropertyLink>(links_))
        if (l.a->processor() == &p || l.b->processor() == &p) unlink(*l.a, *l.b);
    notify([&](NetworkObserver& o) { o.processorRemoving(p); });
    std::unique_ptr<Processor> keep = std::move(*it);
    processors_.erase(it);
    keep->network_ = nullptr;
}

Processor* Network::processor(const std::string& name) const {
    for (auto& p : processors_)
        if (p->name() == name) return p.get();
    return nullptr;
}

std::string Network::uniqueName(const std::string& base) const {
    if (!processor(base)) return base;
    for (int i = 2;; ++i) {
        std::string n = base + std::to_string(i);
        if (!processor(n)) return n;
    }
}

void Network::renameProcessor(Processor& p, const std::string& newName) {
    if (newName == p.name()) return;
    if (newName.empty() || badNameCharacter(newName))
        throw Error("processor name '" + newName + "' must be non-empty without '.' or whitespace");
    if (processor(newName)) throw Error("duplicate processor name '" + newName + "'");
    p.name_ = newName;
}

namespace {
std::pair<std::string, std::string> splitPath(const std::string& path, const char* kind) {
    auto dot = path.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == path.size())
        throw Error(std::string(kind) + " '" + path + "' is not of the form processor.name");
    return {path.substr(0, dot), path.substr(dot + 1)};
}
}  // namespace

Port& Network::findPort(const std::string& path) const {
    auto [pn, name] = splitPath(path, "port");
    Processor* p = processor(pn);
    if (!p) throw Error("port '" + path + "': no processor named '" + pn + "'");
    if (Port* port = p->port(name)) return *port;
    std::vector<std::string> names;
    for (auto* i : p->inports()) names.push_back(i->name());
    for (auto* o : p->outports()) names.push_back(o->name());
    throw Error("port '" + path + "': " + p->label() + " has no port '" + name +
                "' (ports: " + join(names, ", ") + ")");
}

Property& Network::findProperty(const std::string& path) const {
    auto [pn, id] = splitPath(path, "property");
    Processor* p = processor(pn);
    if (!p) throw Error("property '" + path + "': no processor named '" + pn + "'");
    if (Property* prop = p->property(id)) return *prop;
    std::vector<std::string> ids;
    for (auto* q : p->properties()) ids.push_back(q->id());
    throw Error("property '" + path + "': " + p->label() + " has no property '" + id +
                "' (properties: " + join(ids, ", ") + ")");
}

bool Network::reaches(const Processor& from, const Processor& to) const {
    if (&from == &to) return true;
    for (auto* d : downstream(from))
        if (d == &to) return true;
    return false;
}

std::string Network::connectionProblem(const OutportBase& from, const InportBase& to) const {
    if (!from.processor() || from.processor()->network() != this ||
        !to.processor() || to.processor()->network() != this)
        return "both ports must belong to processors of this network";
    if (!to.accepts(from))
        return "cannot connect '" + from.path() + "' (" + from.dataTypeName() + ") to '" +
               to.path() + "' (" + to.dataTypeName() + "): the data types differ";
    if (to.isConnected()) {
        if (to.connectedOutport() == &from)
            return "'" + from.path() + "' is already connected to '" + to.path() + "'";
        return "inport '" + to.path() + "' is already connected to '" +
               to.connectedOutport()->path() + "'";
    }
    if (reaches(*to.processor(), *from.processor()))
        return "connecting '" + from.path() + "' to '" + to.path() + "' would create a cycle";
    return {};
}

void Network::connect(OutportBase& from, InportBase& to, std::size_t at) {
    std::string problem = connectionProblem(from, to);
    if (!problem.empty()) throw Error(problem);
    to.connected_ = &from;
    // Whatever the inport consumed came from elsewhere: the new outport's data is new to it,
    // even where the two outports' generation counters happen to agree.
    to.consumedGeneration_ = ~std::uint64_t(0);
    from.connections_.push_back(&to);
    Connection c{&from, &to};
    connections_.insert(connections_.begin() + std::ptrdiff_t(std::min(at, connections_.size())), c);
    to.processor()->invalidate(InvalidationLevel::InvalidPorts);
    notify([&](NetworkObserver& o) { o.connectionAdded(c); });
}

void Network::disconnect(OutportBase& from, InportBase& to) {
    Connection c{&from, &to};
    auto it = std::find(connections_.begin(), connections_.end(), c);
    if (it == connections_.end())
        throw Error("'" + from.path() + "' is not connected to '" + to.path() + "'");
    connections_.erase(it);
    std::erase(from.connections_, &to);
    to.connected_ = nullptr;
    to.consumedGeneration_ = ~std::uint64_t(0);
    to.processor()->invalidate(InvalidationLevel::InvalidPorts);
    notify([&](NetworkObserver& o) { o.connectionRemoved(c); });
}

bool Network::isConnected(const OutportBase& from, const InportBase& to) const {
    return to.connectedOutport() == &from;
}

void Network::link(Property& a, Property& b, std::size_t at) {
    if (&a == &b) throw Error("cannot link property '" + a.path() + "' to itself");
    if (!a.processor() || a.processor()->network() != this || !b.processor() ||
        b.processor()->network() != this)
        throw Error("both linked properties must belong to processors of this network");
    if (!a.canLinkTo(b))
        throw Error("cannot link '" + a.path() + "' (" + a.typeName() + ") to '" + b.path() +
                    "' (" + b.typeName() + "): the property types differ");
    if (isLinked(a, b)) throw Error("'" + a.path() + "' and '" + b.path() + "' are already linked");
    PropertyLink l{&a, &b};
    links_.insert(links_.begin() + std::ptrdiff_t(std::min(at, links_.size())), l);
    try {
        PropagationGuard guard(propagating_, &a);
        b.setFrom(a);
    } catch (...) {
        std::erase(links_, l);
        throw;
    }
    notify([&](NetworkObserver& o) { o.linkAdded(l); });
}

void Network::unlink(Property& a, Property& b) {
    auto it = std::find_if(links_.begin(), links_.end(), [&](const PropertyLink& l) {
        return (l.a == &a && l.b == &b) || (l.a == &b && l.b == &a);
    });
    if (it == links_.end()) throw Error("'" + a.path() + "' and '" + b.path() + "' are not linked");
    PropertyLink l = *it;
    links_.erase(it);
    notify([&](NetworkObserver& o) { o.linkRemoved(l); });
}

bool Network::isLinked(const Property& a, const Property& b) const {
    return std::any_of(links_.begin(), links_.end(), [&](const PropertyLink& l) {
        return (l.a == &a && l.b == &b) || (l.a == &b && l.b == &a);
    });
}

void Network::onPropertyChanged(Property& p) {
    if (std::find(propagating_.begin(), propagating_.end(), &p) != propagating_.end()) return;
    {
        // Links form an undirected graph; the guard stops the walk at properties already
        // visited, and leaves the list as it was even when a linked value is refused.
        PropagationGuard guard(propagating_, &p);
        for (auto l : std::vector<PropertyLink>(links_)) {
            Property* other = l.a == &p ? l.b : (l.b == &p ? l.a : nullptr);
            if (!other ||
                std::find(propagating_.begin(), propagating_.end(), other) != propagating_.end())
                continue;
            other->setFrom(p);
        }
    }
    notify([&](NetworkObserver& o) { o.propertyChanged(p); });
}

void Network::onInvalidated(Processor& p) {
    notify([&](NetworkObserver& o) { o.processorInvalidated(p); });
}

namespace {
/// Every processor reachable from p by repeated `neighbours(processor, visit)` calls, each
/// once, in the order of a depth-first walk (p itself not included).
template <class Neighbours>
std::vector<Processor*> reachableFrom(const Processor& p, const Neighbours& neighbours) {
    std::vector<Processor*> out;
    std::vector<const Processor*> stack{&p};
    std::set<const Processor*> seen{&p};
    while (!stack.empty()) {
        const Processor* cur = stack.back();
        stack.pop_back();
        neighbours(*cur, [&](Processor* next) {
            if (seen.insert(next).second) {
                out.push_back(next);
                stack.push_back(next);
            }
        });
    }
    return out;
}
}  // namespace

std::vector<Processor*> Network::upstream(const Processor& p) const {
    return reachableFrom(p, [](const Processor& cur, const auto& visit) {
        for (auto* in : cur.inports())
            if (in->connectedOutport()) visit(in->connectedOutport()->processor());
    });
}

std::vector<Processor*> Network::downstream(const Processor& p) const {
    return reachableFrom(p, [](const Processor& cur, const auto& visit) {
        for (auto* outp : cur.outports())
            for (auto* in : outp->connections()) visit(in->processor());
    });
}

std::vector<NetworkProblem> Network::validate() const {
    std::vector<NetworkProblem> problems;
    for (auto& p : processors_) {
        for (auto* in : p->inports()) {
            if (!in->isOptional() && !in->isConnected())
                problems.push_back({"required inport '" + in->path() + "' (" +
                                        in->dataTypeName() + ") is not connected",
                                    p.get()});
        }
        // connect() refuses cycles; this finds any that were made some other way.
        bool cyclic = false;
        for (auto* out : p->outports())
            for (auto* in : out->connections())
                if (reaches(*in->processor(), *p)) cyclic = true;
        if (cyclic) problems.push_back({p->label() + " is part of a cycle", p.get()});
    }
    return problems;
}

std::vector<NetworkProblem> Network::checkInputFiles() const {
    std::vector<NetworkProblem> problems;
    for (auto& p : processors_)
        for (auto& m : p->inputFileProblems()) problems.push_back({p->label() + ": " + m, p.get()});
    return problems;
}

std::filesystem::path Network::baseDirectory() const {
    if (filePath_.empty()) return std::filesystem::current_path();
    return std::filesystem::absolute(filePath_).parent_path();
}

void Network::setOutputDirectory(std::filesystem::path p) {
    outputDir_ = std::move(p);
    for (auto& proc : processors_) proc->invalidate(InvalidationLevel::InvalidResult);
    notify([&](NetworkObserver& o) { o.settingsChanged(); });
}

void Network::setImageSize(glm::ivec2 size) {
    if (size.x < 1 || size.y < 1 || size.x > 16384 || size.y > 16384)
        throw ValueError("image size " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                         " is outside 1x1 .. 16384x16384");
    if (size == imageSize_) return;
    imageSize_ = size;
    invalidateImageSized();
    notify([&](NetworkObserver& o) { o.settingsChanged(); });
}

void Network::invalidateImageSized() {
    for (auto& proc : processors_)
        if (proc->usesImageSize()) proc->invalidate(InvalidationLevel::InvalidResult);
}

void Network::addObserver(NetworkObserver* o) {
    if (std::find(observers_.begin(), observers_.end(), o) == observers_.end()) observers_.push_back(o);
}

void Network::removeObserver(NetworkObserver* o) { std::erase(observers_, o); }

}  // namespace lucent
