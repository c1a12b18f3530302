#pragma once
// The network: processors, connections between their ports and links between their
// properties. It validates what is added and tells observers about every change.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/processor.h"

namespace lucent {

struct Connection {
    OutportBase* from = nullptr;
    InportBase* to = nullptr;
    bool operator==(const Connection&) const = default;
};

/// Links keep two properties of the same type equal; a change on either side propagates.
struct PropertyLink {
    Property* a = nullptr;
    Property* b = nullptr;
    bool operator==(const PropertyLink&) const = default;
};

class NetworkObserver {
public:
    virtual ~NetworkObserver() = default;
    virtual void processorAdded(Processor&) {}
    /// Called before the processor is destroyed.
    virtual void processorRemoving(Processor&) {}
    virtual void connectionAdded(const Connection&) {}
    virtual void connectionRemoved(const Connection&) {}
    virtual void linkAdded(const PropertyLink&) {}
    virtual void linkRemoved(const PropertyLink&) {}
    virtual void propertyChanged(Property&) {}
    virtual void processorInvalidated(Processor&) {}
    virtual void settingsChanged() {}
};

/// A problem found by validate(): what is wrong and which processor, if any.
struct NetworkProblem {
    std::string message;
    Processor* processor = nullptr;
};

class Network {
public:
    Network();
    ~Network();
    Network(const Network&) = delete;
    Network& operator=(const Network&) = delete;

    /// Where add, connect and link put the new element in their list: the end, or an index
    /// (an editor's undo puts a removed element back where it was, so a saved file does
    /// not change order).
    static constexpr std::size_t kAppend = static_cast<std::size_t>(-1);

    /// Adds and names a processor. Throws Error when the name is empty, has a '.' or is taken.
    Processor& addProcessor(std::unique_ptr<Processor> p, const std::string& name,
                            std::size_t at = kAppend);
    /// Removes its connections and links first.
    void removeProcessor(Processor& p);
    Processor* processor(const std::string& name) const;
    const std::vector<std::unique_ptr<Processor>>& processors() const { return processors_; }
    /// A name not used yet, from a base ("Raycaster" -> "Raycaster", "Raycaster2", ...).
    std::string uniqueName(const std::string& base) const;
    void renameProcessor(Processor& p, const std::string& newName);

    /// Looks up "processor.port" / "processor.property"; throws Error with what exists.
    Port& findPort(const std::string& path) const;
    Property& findProperty(const std::string& path) const;

    /// Throws Error (naming both ports and both types) on a type mismatch, an occupied
    /// inport, ports of the same direction, or when the connection would close a cycle.
    void connect(OutportBase& from, InportBase& to, std::size_t at = kAppend);
    void disconnect(OutportBase& from, InportBase& to);
    bool isConnected(const OutportBase& from, const InportBase& to) const;
    const std::vector<Connection>& connections() const { return connections_; }
    /// Why `from` cannot be connected to `to`, or "" when it can (the editor shows this).
    std::string connectionProblem(const OutportBase& from, const InportBase& to) const;

    /// Links two properties of the same type; b takes a's value now. Throws Error otherwise.
    void link(Property& a, Property& b, std::size_t at = kAppend);
    void unlink(Property& a, Property& b);
    bool isLinked(const Property& a, const Property& b) const;
    const std::vector<PropertyLink>& links() const { return links_; }

    /// Every problem that keeps the network from being evaluated: required inports left
    /// unconnected, cycles, dangling references.
    std::vector<NetworkProblem> validate() const;
    /// Every processor's inputFileProblems(): input files that are missing or not regular
    /// files. Separate from validate(), which looks at the network alone.
    std::vector<NetworkProblem> checkInputFiles() const;

    /// Processors that feed p, directly or not.
    std::vector<Processor*> upstream(const Processor& p) const;
    std::vector<Processor*> downstream(const Processor& p) const;

    // Settings that belong to the network file.
    /// The network file; relative input paths resolve against its folder.
    const std::filesystem::path& filePath() const { return filePath_; }
    void setFilePath(std::filesystem::path p) { filePath_ = std::move(p); }
    std::filesystem::path baseDirectory() const;
    /// Relative output paths resolve against this (default: the current directory).
    const std::filesystem::path& outputDirectory() const { return outputDir_; }
    void setOutputDirectory(std::filesystem::path p);
    /// Size of rendered images; changing it invalidates the processors that use it
    /// (Processor::usesImageSize) and through their new data what they feed.
    glm::ivec2 imageSize() const { return imageSize_; }
    void setImageSize(glm::ivec2 size);
    /// Invalidates every processor whose result depends on the image size.
    void invalidateImageSized();

    void addObserver(NetworkObserver* o);
    void removeObserver(NetworkObserver* o);

private:
    friend class Processor;
    void onPropertyChanged(Property& p);
    void onInvalidated(Processor& p);
    bool reaches(const Processor& from, const Processor& to) const;
    template <class F> void notify(F&& f);

    std::vector<std::unique_ptr<Processor>> processors_;
    std::vector<Connection> connections_;
    std::vector<PropertyLink> links_;
    std::vector<NetworkObserver*> observers_;
    std::vector<Property*> propagating_;
    std::filesystem::path filePath_;
    std::filesystem::path outputDir_;
    glm::ivec2 imageSize_{512, 512};
};

}  // namespace lucent
