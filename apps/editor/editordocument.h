#pragma once
// The editor's model: one network plus its undo stack. Every edit goes through a command
// object on the QUndoStack (never whole-network snapshots). Commands name processors, ports
// and properties by their paths, because undoing a removal creates a new Processor object.
// No widgets here, so the model is testable under QT_QPA_PLATFORM=offscreen.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>
#include <QUndoStack>

#include "core/network.h"
#include "core/networkxml.h"
#include "core/registry.h"

namespace lucent::editor {

/// Everything needed to re-create a removed processor exactly.
struct ProcessorSnapshot {
    std::string type;
    std::string name;
    std::size_t index = 0;  // in the network's processor list: undo puts it back there
    std::vector<std::pair<std::string, std::string>> properties;  // id -> exact string
    std::vector<std::pair<std::string, std::string>> metaData;
    std::vector<std::pair<std::string, std::string>> connections;  // from path, to path
    std::vector<std::size_t> connectionIndices;                    // in connections(), ascending
    std::vector<std::pair<std::string, std::string>> links;        // property paths
    std::vector<std::size_t> linkIndices;                          // in links(), ascending
};

class EditorDocument : public QObject, public NetworkObserver {
    Q_OBJECT
public:
    explicit EditorDocument(const ProcessorRegistry& registry, QObject* parent = nullptr);
    ~EditorDocument() override;

    Network& network() { return *network_; }
    const Network& network() const { return *network_; }
    const ProcessorRegistry& registry() const { return registry_; }
    QUndoStack* undoStack() { return &undo_; }

    /// The file this document was loaded from or saved to (empty for a new network).
    const std::filesystem::path& filePath() const { return filePath_; }
    bool isDirty() const { return !undo_.isClean(); }

    /// Replaces the network with an empty one; clears the undo stack.
    void newNetwork();
    /// Loads a network file, going on past problems in single elements; the returned issues
    /// are for the log. Throws NetworkLoadError when the file cannot be read at all (the
    /// current network is kept then). Processors without a position get a layered layout.
    std::vector<NetworkIssue> load(const std::filesystem::path& file);
    /// Saves atomically through core's saveNetwork and marks the document clean. Throws Error.
    void save(const std::filesystem::path& file);

    // ---- Edits. Each pushes one undoable command, or returns false with the reason in
    // *error (nothing is pushed then).
    /// Adds a processor of `type` at `pos`; returns its unique name, or "" on failure.
    std::string addProcessor(const std::string& type, QPointF pos, std::string* error = nullptr);
    bool removeProcessor(const std::string& name, std::string* error = nullptr);
    bool connectPorts(const std::string& fromPath, const std::string& toPath,
                      std::string* error = nullptr);
    bool disconnectPorts(const std::string& fromPath, const std::string& toPath,
                         std::string* error = nullptr);
    /// Parses and applies at once (edits are live); consecutive edits of the same property
    /// merge into one command until breakMerge() is called.
    bool setProperty(const std::string& path, const std::string& value,
                     std::string* error = nullptr);
    /// Ends the current run of mergeable edits (a new drag or a new text entry starts).
    void breakMerge() { ++mergeEpoch_; }
    /// Moves nodes (one command for all of them): each entry is name, old and new position.
    void moveNodes(const std::vector<std::tuple<std::string, QPointF, QPointF>>& moves);
    bool linkProperties(const std::string& a, const std::string& b, std::string* error = nullptr);
    bool unlinkProperties(const std::string& a, const std::string& b,
                          std::string* error = nullptr);
    /// Deletes connections, then processors, as one undoable step.
    void removeSelection(const std::vector<std::string>& processors,
                         const std::vector<std::pair<std::string, std::string>>& connections);

    // ---- Helpers shared with the commands and the views.
    static std::optional<QPointF> position(const Processor& p);
    static void setPosition(Processor& p, QPointF pos);
    ProcessorSnapshot snapshot(const Processor& p) const;
    /// Re-creates a processor from a snapshot, with its connections and links.
    void restore(const ProcessorSnapshot& s);
    Processor& processorOrThrow(const std::string& name) const;
    int mergeEpoch() const { return mergeEpoch_; }

    /// Positions for processors that have none: layers by longest path from the sources.
    static void layoutMissingPositions(Network& net);

signals:
    /// Before the network object is replaced (observers of the old one must detach).
    void networkAboutToReset();
    void networkReset();
    void nodeAdded(const QString& name);
    void nodeRemoving(const QString& name);
    void edgeAdded(const QString& from, const QString& to);
    void edgeRemoved(const QString& from, const QString& to);
    void linksChanged();
    void propertyValueChanged(const QString& path);
    void nodeMoved(const QString& name, QPointF pos);
    /// Anything that may change the rendered result.
    void networkChanged();
    void filePathChanged();
    void message(const QString& text);

private:
    // NetworkObserver
    void processorAdded(Processor& p) override;
    void processorRemoving(Processor& p) override;
    void connectionAdded(const Connection& c) override;
    void connectionRemoved(const Connection& c) override;
    void linkAdded(const PropertyLink&) override;
    void linkRemoved(const PropertyLink&) override;
    void propertyChanged(Property& p) override;
    void settingsChanged() override;

    void replaceNetwork(std::unique_ptr<Network> net);

    const ProcessorRegistry& registry_;
    std::unique_ptr<Network> network_;
    QUndoStack undo_;
    std::filesystem::path filePath_;
    int mergeEpoch_ = 0;
};

}  // namespace lucent::editor
