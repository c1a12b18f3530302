#include "apps/editor/editordocument.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include <QUndoCommand>

#include "core/error.h"

namespace lucent::editor {

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

OutportBase& outportAt(const Network& net, const std::string& path) {
    Port& p = net.findPort(path);
    if (p.isInport()) throw Error("'" + path + "' is an inport, not an outport");
    return static_cast<OutportBase&>(p);
}

InportBase& inportAt(const Network& net, const std::string& path) {
    Port& p = net.findPort(path);
    if (!p.isInport()) throw Error("'" + path + "' is an outport, not an inport");
    return static_cast<InportBase&>(p);
}

/// Base of all commands: redo/undo never let an exception escape into Qt (the commands are
/// checked before they are pushed, so a failure here means the network changed under us).
class Command : public QUndoCommand {
public:
    Command(EditorDocument& doc, const QString& text) : doc_(doc) { setText(text); }
    void redo() final { guarded([this] { doRedo(); }); }
    void undo() final { guarded([this] { doUndo(); }); }

protected:
    virtual void doRedo() = 0;
    virtual void doUndo() = 0;
    EditorDocument& doc_;

private:
    void guarded(const std::function<void()>& f) {
        try {
            f();
        } catch (const std::exception& e) {
            emit doc_.message(QStringLiteral("%1 failed: %2").arg(text(), e.what()));
        }
    }
};

class AddProcessorCommand : public Command {
public:
    AddProcessorCommand(EditorDocument& doc, std::string type, std::string name, QPointF pos)
        : Command(doc, QStringLiteral("Add %1").arg(qstr(name))), type_(std::move(type)),
          name_(std::move(name)), pos_(pos) {}

protected:
    void doRedo() override {
        auto p = doc_.registry().create(type_);
        EditorDocument::setPosition(*p, pos_);
        doc_.network().addProcessor(std::move(p), name_);
    }
    void doUndo() override { doc_.network().removeProcessor(doc_.processorOrThrow(name_)); }

private:
    std::string type_, name_;
    QPointF pos_;
};

class RemoveProcessorCommand : public Command {
public:
    RemoveProcessorCommand(EditorDocument& doc, ProcessorSnapshot snap)
        : Command(doc, QStringLiteral("Remove %1").arg(qstr(snap.name))), snap_(std::move(snap)) {}

protected:
    void doRedo() override { doc_.network().removeProcessor(doc_.processorOrThrow(snap_.name)); }
    void doUndo() override { doc_.restore(snap_); }

private:
    ProcessorSnapshot snap_;
};

class ConnectCommand : public Command {
public:
    ConnectCommand(EditorDocument& doc, std::string from, std::string to, bool connect)
        : Command(doc, QStringLiteral("%1 %2 \u2192 %3")
                           .arg(connect ? "Connect" : "Disconnect", qstr(from), qstr(to))),
          from_(std::move(from)), to_(std::move(to)), connect_(connect) {}

protected:
    void doRedo() override { apply(connect_); }
    void doUndo() override { apply(!connect_); }

private:
    void apply(bool connect) {
        auto& net = doc_.network();
        auto& out = outportAt(net, from_);
        auto& in = inportAt(net, to_);
        if (connect) {
            // Undoing a disconnect puts the connection back where it was in the list.
            net.connect(out, in, connect_ ? Network::kAppend : index_);
        } else {
            const auto& all = net.connections();
            index_ = std::size_t(std::find(all.begin(), all.end(), Connection{&out, &in}) - all.begin());
            net.disconnect(out, in);
        }
    }
    std::string from_, to_;
    bool connect_;
    std::size_t index_ = Network::kAppend;
};

class SetPropertyCommand : public Command {
public:
    SetPropertyCommand(EditorDocument& doc, std::string path, std::string oldValue,
                       std::string newValue, int epoch)
        : Command(doc, QStringLiteral("Set %1").arg(qstr(path))), path_(std::move(path)),
          old_(std::move(oldValue)), new_(std::move(newValue)), epoch_(epoch) {}

    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override {
        auto* o = dynamic_cast<const SetPropertyCommand*>(other);
        if (!o || o->path_ != path_ || o->epoch_ != epoch_) return false;
        new_ = o->new_;
        // An edit that ends where it started leaves nothing to undo.
        setObsolete(new_ == old_);
        return true;
    }

protected:
    void doRedo() override {
        // The value was applied live before the push; the first redo only records it.
        if (firstRedo_) {
            firstRedo_ = false;
            return;
        }
        doc_.network().findProperty(path_).fromString(new_);
    }
    void doUndo() override { doc_.network().findProperty(path_).fromString(old_); }

private:
    std::string path_, old_, new_;
    int epoch_;
    bool firstRedo_ = true;
};

class MoveNodesCommand : public Command {
public:
    using Moves = std::vector<std::tuple<std::string, QPointF, QPointF>>;
    MoveNodesCommand(EditorDocument& doc, Moves moves)
        : Command(doc, moves.size() == 1
                           ? QStringLiteral("Move %1").arg(qstr(std::get<0>(moves[0])))
                           : QStringLiteral("Move %1 processors").arg(moves.size())),
          moves_(std::move(moves)) {}

protected:
    void doRedo() override { apply(true); }
    void doUndo() override { apply(false); }

private:
    void apply(bool forward) {
        for (auto& [name, from, to] : moves_) {
            Processor& p = doc_.processorOrThrow(name);
            QPointF pos = forward ? to : from;
            EditorDocument::setPosition(p, pos);
            emit doc_.nodeMoved(qstr(name), EditorDocument::position(p).value_or(pos));
        }
    }
    Moves moves_;
};

class LinkCommand : public Command {
public:
    LinkCommand(EditorDocument& doc, std::string a, std::string b, bool link)
        : Command(doc, QStringLiteral("%1 %2 \u2194 %3")
                           .arg(link ? "Link" : "Unlink", qstr(a), qstr(b))),
          a_(std::move(a)), b_(std::move(b)), link_(link) {
        // Linking copies a's value into b: undo gives b its value back.
        bValue_ = doc.network().findProperty(b_).toString();
    }

protected:
    void doRedo() override { apply(link_); }
    void doUndo() override { apply(!link_); }

private:
    void apply(bool link) {
        auto& net = doc_.network();
        Property& a = net.findProperty(a_);
        Property& b = net.findProperty(b_);
        if (link) {
            // Undoing an unlink puts the link back where it was in the list.
            net.link(a, b, link_ ? Network::kAppend : index_);
        } else {
            const auto& all = net.links();
            auto it = std::find_if(all.begin(), all.end(), [&](const PropertyLink& l) {
                return (l.a == &a && l.b == &b) || (l.a == &b && l.b == &a);
            });
            index_ = std::size_t(it - all.begin());
            net.unlink(a, b);
            if (link_) b.fromString(bValue_);
        }
    }
    std::string a_, b_, bValue_;
    bool link_;
    std::size_t index_ = Network::kAppend;
};

void setError(std::string* error, const std::string& text) {
    if (error) *error = text;
}

std::string defaultName(const std::string& type) {
    std::string n = type;
    if (!n.empty()) n[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(n[0])));
    return n;
}

}  // namespace

EditorDocument::EditorDocument(const ProcessorRegistry& registry, QObject* parent)
    : QObject(parent), registry_(registry), network_(std::make_unique<Network>()) {
    network_->addObserver(this);
}

EditorDocument::~EditorDocument() {
    // The network outlives this observer only for the duration of its own destructor.
    network_->removeObserver(this);
}

void EditorDocument::replaceNetwork(std::unique_ptr<Network> net) {
    emit networkAboutToReset();
    undo_.clear();
    network_->removeObserver(this);
    network_ = std::move(net);
    network_->addObserver(this);
    undo_.setClean();
    emit networkReset();
    emit networkChanged();
}

void EditorDocument::newNetwork() {
    replaceNetwork(std::make_unique<Network>());
    filePath_.clear();
    emit filePathChanged();
}

std::vector<NetworkIssue> EditorDocument::load(const std::filesystem::path& file) {
    std::vector<NetworkIssue> issues;
    auto net = loadNetwork(file, registry_, &issues);
    if (!net) throw NetworkLoadError(issues);
    layoutMissingPositions(*net);
    filePath_ = std::filesystem::absolute(file);
    replaceNetwork(std::move(net));
    emit filePathChanged();
    return issues;
}

void EditorDocument::save(const std::filesystem::path& file) {
    auto abs = std::filesystem::absolute(file);
    saveNetwork(*network_, abs);
    if (abs != filePath_) {
        filePath_ = abs;
        network_->setFilePath(abs);
        emit filePathChanged();
    }
    undo_.setClean();
}

Processor& EditorDocument::processorOrThrow(const std::string& name) const {
    if (Processor* p = network_->processor(name)) return *p;
    throw Error("no processor named '" + name + "'");
}

// ---- edits

std::string EditorDocument::addProcessor(const std::string& type, QPointF pos,
                                         std::string* error) {
    if (!registry_.has(type)) {
        setError(error, "unknown processor type '" + type + "'");
        return {};
    }
    std::string name = network_->uniqueName(defaultName(type));
    undo_.push(new AddProcessorCommand(*this, type, name, pos));
    if (!network_->processor(name)) {
        setError(error, "could not add a processor of type '" + type + "'");
        return {};
    }
    return name;
}

bool EditorDocument::removeProcessor(const std::string& name, std::string* error) {
    Processor* p = network_->processor(name);
    if (!p) {
        setError(error, "no processor named '" + name + "'");
        return false;
    }
    undo_.push(new RemoveProcessorCommand(*this, snapshot(*p)));
    return true;
}

bool EditorDocument::connectPorts(const std::string& fromPath, const std::string& toPath,
                                  std::string* error) {
    try {
        auto& out = outportAt(*network_, fromPath);
        auto& in = inportAt(*network_, toPath);
        std::string problem = network_->connectionProblem(out, in);
        if (!problem.empty()) {
            setError(error, problem);
            return false;
        }
    } catch (const std::exception& e) {
        setError(error, e.what());
        return false;
    }
    undo_.push(new ConnectCommand(*this, fromPath, toPath, true));
    return true;
}

bool EditorDocument::disconnectPorts(const std::string& fromPath, const std::string& toPath,
                                     std::string* error) {
    try {
        auto& out = outportAt(*network_, fromPath);
        auto& in = inportAt(*network_, toPath);
        if (!network_->isConnected(out, in)) {
            setError(error, "'" + fromPath + "' is not connected to '" + toPath + "'");
            return false;
        }
    } catch (const std::exception& e) {
        setError(error, e.what());
        return false;
    }
    undo_.push(new ConnectCommand(*this, fromPath, toPath, false));
    return true;
}

bool EditorDocument::setProperty(const std::string& path, const std::string& value,
                                 std::string* error) {
    std::string oldValue, newValue;
    try {
        Property& prop = network_->findProperty(path);
        oldValue = prop.toString();
        prop.fromString(value);
        newValue = prop.toString();
    } catch (const std::exception& e) {
        setError(error, e.what());
        return false;
    }
    if (newValue == oldValue) return true;
    undo_.push(new SetPropertyCommand(*this, path, oldValue, newValue, mergeEpoch_));
    return true;
}

void EditorDocument::moveNodes(const std::vector<std::tuple<std::string, QPointF, QPointF>>& moves) {
    std::vector<std::tuple<std::string, QPointF, QPointF>> real;
    for (auto& m : moves)
        if (std::get<1>(m) != std::get<2>(m) && network_->processor(std::get<0>(m)))
            real.push_back(m);
    if (real.empty()) return;
    undo_.push(new MoveNodesCommand(*this, std::move(real)));
}

bool EditorDocument::linkProperties(const std::string& a, const std::string& b,
                                    std::string* error) {
    try {
        Property& pa = network_->findProperty(a);
        Property& pb = network_->findProperty(b);
        if (&pa == &pb) throw Error("cannot link property '" + a + "' to itself");
        if (!pa.canLinkTo(pb))
            throw Error("cannot link '" + a + "' (" + pa.typeName() + ") to '" + b + "' (" +
                        pb.typeName() + "): the property types differ");
        if (network_->isLinked(pa, pb))
            throw Error("'" + a + "' and '" + b + "' are already linked");
    } catch (const std::exception& e) {
        setError(error, e.what());
        return false;
    }
    undo_.push(new LinkCommand(*this, a, b, true));
    return true;
}

bool EditorDocument::unlinkProperties(const std::string& a, const std::string& b,
                                      std::string* error) {
    try {
        Property& pa = network_->findProperty(a);
        Property& pb = network_->findProperty(b);
        if (!network_->isLinked(pa, pb)) throw Error("'" + a + "' and '" + b + "' are not linked");
    } catch (const std::exception& e) {
        setError(error, e.what());
        return false;
    }
    undo_.push(new LinkCommand(*this, a, b, false));
    return true;
}

void EditorDocument::removeSelection(
    const std::vector<std::string>& processors,
    const std::vector<std::pair<std::string, std::string>>& connections) {
    if (processors.empty() && connections.empty()) return;
    undo_.beginMacro(QStringLiteral("Delete %1 item(s)").arg(processors.size() + connections.size()));
    for (auto& [from, to] : connections) {
        bool ownerRemoved = false;
        for (auto& n : processors)
            if (from.rfind(n + ".", 0) == 0 || to.rfind(n + ".", 0) == 0) ownerRemoved = true;
        // Removing a processor takes its connections with it (and restores them on undo).
        if (!ownerRemoved) disconnectPorts(from, to);
    }
    for (auto& n : processors) removeProcessor(n);
    undo_.endMacro();
}

// ---- helpers

std::optional<QPointF> EditorDocument::position(const Processor& p) {
    for (auto& [k, v] : p.metaData()) {
        if (k != "position") continue;
        std::istringstream in(v);
        double x, y;
        if (in >> x >> y) return QPointF(x, y);
    }
    return std::nullopt;
}

void EditorDocument::setPosition(Processor& p, QPointF pos) {
    // Whole numbers keep the files readable and the round trip exact.
    std::string value = std::to_string(static_cast<long long>(std::lround(pos.x()))) + " " +
                        std::to_string(static_cast<long long>(std::lround(pos.y())));
    for (auto& [k, v] : p.metaData()) {
        if (k == "position") {
            v = value;
            return;
        }
    }
    p.metaData().emplace_back("position", value);
}

ProcessorSnapshot EditorDocument::snapshot(const Processor& p) const {
    ProcessorSnapshot s;
    s.type = p.info().type;
    s.name = p.name();
    const auto& all = network_->processors();
    s.index = std::size_t(std::find_if(all.begin(), all.end(), [&](auto& u) { return u.get() == &p; }) -
                          all.begin());
    for (auto* prop : p.properties()) s.properties.emplace_back(prop->id(), prop->toString());
    s.metaData = p.metaData();
    for (std::size_t i = 0; i < network_->connections().size(); ++i) {
        const Connection& c = network_->connections()[i];
        if (c.from->processor() != &p && c.to->processor() != &p) continue;
        s.connections.emplace_back(c.from->path(), c.to->path());
        s.connectionIndices.push_back(i);
    }
    for (std::size_t i = 0; i < network_->links().size(); ++i) {
        const PropertyLink& l = network_->links()[i];
        if (l.a->processor() != &p && l.b->processor() != &p) continue;
        s.links.emplace_back(l.a->path(), l.b->path());
        s.linkIndices.push_back(i);
    }
    return s;
}

void EditorDocument::restore(const ProcessorSnapshot& s) {
    auto p = registry_.create(s.type);
    for (auto& [id, value] : s.properties)
        if (Property* prop = p->property(id)) prop->fromString(value);
    p->metaData() = s.metaData;
    // Back where they were: ascending indices, each insert making room for the next.
    network_->addProcessor(std::move(p), s.name, s.index);
    for (std::size_t i = 0; i < s.connections.size(); ++i)
        network_->connect(outportAt(*network_, s.connections[i].first),
                          inportAt(*network_, s.connections[i].second), s.connectionIndices[i]);
    for (std::size_t i = 0; i < s.links.size(); ++i)
        network_->link(network_->findProperty(s.links[i].first),
                       network_->findProperty(s.links[i].second), s.linkIndices[i]);
}

void EditorDocument::layoutMissingPositions(Network& net) {
    std::vector<Processor*> missing;
    double maxY = -1e9;
    bool anyPlaced = false;
    for (auto& p : net.processors()) {
        if (auto pos = position(*p)) {
            maxY = std::max(maxY, pos->y());
            anyPlaced = true;
        } else {
            missing.push_back(p.get());
        }
    }
    if (missing.empty()) return;
    // Layer = longest path from a source, so data flows top to bottom.
    std::map<const Processor*, int> layer;
    std::function<int(const Processor*, int)> depth = [&](const Processor* p, int guard) {
        auto it = layer.find(p);
        if (it != layer.end()) return it->second;
        int d = 0;
        if (guard < 256)
            for (auto* in : p->inports())
                if (in->connectedOutport())
                    d = std::max(d, depth(in->connectedOutport()->processor(), guard + 1) + 1);
        layer[p] = d;
        return d;
    };
    std::map<int, int> column;
    const double top = anyPlaced ? maxY + 130.0 : 0.0;
    for (Processor* p : missing) {
        int l = depth(p, 0);
        int c = column[l]++;
        setPosition(*p, QPointF(c * 190.0, top + l * 120.0));
    }
}

// ---- NetworkObserver: core's notifications become Qt signals for the views.

void EditorDocument::processorAdded(Processor& p) {
    emit nodeAdded(qstr(p.name()));
    emit networkChanged();
}

void EditorDocument::processorRemoving(Processor& p) {
    emit nodeRemoving(qstr(p.name()));
    emit networkChanged();
}

void EditorDocument::connectionAdded(const Connection& c) {
    emit edgeAdded(qstr(c.from->path()), qstr(c.to->path()));
    emit networkChanged();
}

void EditorDocument::connectionRemoved(const Connection& c) {
    emit edgeRemoved(qstr(c.from->path()), qstr(c.to->path()));
    emit networkChanged();
}

void EditorDocument::linkAdded(const PropertyLink&) { emit linksChanged(); }
void EditorDocument::linkRemoved(const PropertyLink&) { emit linksChanged(); }

void EditorDocument::propertyChanged(Property& p) {
    emit propertyValueChanged(qstr(p.path()));
    emit networkChanged();
}

void EditorDocument::settingsChanged() { emit networkChanged(); }

}  // namespace lucent::editor
