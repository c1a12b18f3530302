// Model-level tests of the editor: every edit is a command on the undo stack; undo and redo
// restore the network exactly; saving keeps node positions and is deterministic.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "apps/editor/editordocument.h"
#include "core/fileutil.h"
#include "core/properties.h"
#include "processors/builtin.h"

using namespace lucent;
using namespace lucent::editor;

namespace {

const ProcessorRegistry& registry() {
    static ProcessorRegistry r = [] {
        ProcessorRegistry reg;
        registerBuiltinProcessors(reg);
        return reg;
    }();
    return r;
}

std::filesystem::path tempDir() {
    auto d = std::filesystem::temp_directory_path() /
             ("lucent_editor_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

std::filesystem::path showcase() {
    return std::filesystem::path(LUCENT_SOURCE_DIR) / "networks" / "showcase.xml";
}

}  // namespace

TEST(EditorDocument, AddProcessorUndoRedo) {
    EditorDocument doc(registry());
    std::string name = doc.addProcessor("Raycaster", QPointF(10, 20));
    ASSERT_EQ(name, "raycaster");
    ASSERT_NE(doc.network().processor("raycaster"), nullptr);
    EXPECT_TRUE(doc.isDirty());
    auto pos = EditorDocument::position(*doc.network().processor("raycaster"));
    ASSERT_TRUE(pos.has_value());
    EXPECT_EQ(*pos, QPointF(10, 20));

    EXPECT_EQ(doc.addProcessor("Raycaster", QPointF()), "raycaster2");
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.network().processors().empty());
    EXPECT_FALSE(doc.isDirty());
    doc.undoStack()->redo();
    EXPECT_NE(doc.network().processor("raycaster"), nullptr);

    std::string error;
    EXPECT_EQ(doc.addProcessor("NoSuchType", QPointF(), &error), "");
    EXPECT_NE(error.find("NoSuchType"), std::string::npos);
}

TEST(EditorDocument, ConnectAndDisconnectUndoRedo) {
    EditorDocument doc(registry());
    doc.addProcessor("VolumeSource", QPointF());
    doc.addProcessor("EntryExitPoints", QPointF());
    std::string error;
    ASSERT_TRUE(doc.connectPorts("volumeSource.volume", "entryExitPoints.volume", &error)) << error;
    ASSERT_EQ(doc.network().connections().size(), 1u);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.network().connections().empty());
    doc.undoStack()->redo();
    EXPECT_EQ(doc.network().connections().size(), 1u);

    ASSERT_TRUE(doc.disconnectPorts("volumeSource.volume", "entryExitPoints.volume", &error));
    EXPECT_TRUE(doc.network().connections().empty());
    doc.undoStack()->undo();
    EXPECT_EQ(doc.network().connections().size(), 1u);
}

TEST(EditorDocument, RefusesMismatchedPortsNamingBothTypes) {
    EditorDocument doc(registry());
    doc.addProcessor("VolumeSource", QPointF());
    doc.addProcessor("Raycaster", QPointF());
    int before = doc.undoStack()->count();
    std::string error;
    EXPECT_FALSE(doc.connectPorts("volumeSource.volume", "raycaster.tf", &error));
    EXPECT_NE(error.find("Volume"), std::string::npos) << error;
    EXPECT_NE(error.find("TransferFunction"), std::string::npos) << error;
    EXPECT_EQ(doc.undoStack()->count(), before);  // nothing pushed
    EXPECT_TRUE(doc.network().connections().empty());

    EXPECT_FALSE(doc.connectPorts("raycaster.image", "volumeSource.volume", &error));
    EXPECT_FALSE(error.empty());
}

TEST(EditorDocument, SetPropertyMergesConsecutiveEdits) {
    EditorDocument doc(registry());
    doc.addProcessor("Raycaster", QPointF());
    auto& rate = static_cast<FloatProperty&>(doc.network().findProperty("raycaster.samplingRate"));
    const float original = rate.get();
    int before = doc.undoStack()->count();
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "3"));
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "4"));
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "5"));
    EXPECT_EQ(rate.get(), 5.0f);  // applied live
    EXPECT_EQ(doc.undoStack()->count(), before + 1);
    doc.undoStack()->undo();
    EXPECT_EQ(rate.get(), original);
    doc.undoStack()->redo();
    EXPECT_EQ(rate.get(), 5.0f);

    // A new interaction starts a new command.
    doc.breakMerge();
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "6"));
    EXPECT_EQ(doc.undoStack()->count(), before + 2);
    doc.undoStack()->undo();
    EXPECT_EQ(rate.get(), 5.0f);

    // Invalid values are refused with the reason and leave the value alone.
    std::string error;
    EXPECT_FALSE(doc.setProperty("raycaster.samplingRate", "1000", &error));
    EXPECT_NE(error.find("samplingRate"), std::string::npos) << error;
    EXPECT_EQ(rate.get(), 5.0f);
}

TEST(EditorDocument, RemoveProcessorRestoresConnectionsLinksAndProperties) {
    EditorDocument doc(registry());
    doc.load(showcase());
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "3.5"));
    ASSERT_TRUE(doc.removeProcessor("raycaster"));
    EXPECT_EQ(doc.network().processor("raycaster"), nullptr);
    EXPECT_EQ(doc.network().links().size(), 0u);
    doc.undoStack()->undo();
    Processor* rc = doc.network().processor("raycaster");
    ASSERT_NE(rc, nullptr);
    EXPECT_EQ(rc->property("samplingRate")->toString(), "3.5");
    EXPECT_EQ(doc.network().connections().size(), 6u);
    EXPECT_EQ(doc.network().links().size(), 1u);
    EXPECT_EQ(rc->inport("tf")->connectedOutport()->path(), "tf.tf");
    EXPECT_EQ(doc.network().processor("writer")->inport("image")->connectedOutport()->path(),
              "raycaster.image");
    EXPECT_TRUE(EditorDocument::position(*rc).has_value());
    doc.undoStack()->undo();  // the property edit
    doc.undoStack()->redo();
    doc.undoStack()->redo();
    EXPECT_EQ(doc.network().processor("raycaster"), nullptr);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    // Same content, and the restored processor is back in its place in the list.
    EXPECT_EQ(doc.network().processors().size(), 5u);
    EXPECT_EQ(doc.network().processors()[3]->name(), "raycaster");
    EXPECT_EQ(doc.network().findProperty("raycaster.samplingRate").toString(), "2");
}

TEST(EditorDocument, RemoveSelectionIsOneStep) {
    EditorDocument doc(registry());
    doc.load(showcase());
    int before = doc.undoStack()->count();
    doc.removeSelection({"tf", "eep"}, {{"raycaster.image", "writer.image"}});
    EXPECT_EQ(doc.undoStack()->count(), before + 1);
    EXPECT_EQ(doc.network().processors().size(), 3u);
    EXPECT_EQ(doc.network().connections().size(), 1u);  // source -> raycaster
    doc.undoStack()->undo();
    EXPECT_EQ(doc.network().processors().size(), 5u);
    EXPECT_EQ(doc.network().connections().size(), 6u);
    EXPECT_EQ(doc.network().links().size(), 1u);
}

TEST(EditorDocument, LinkUnlinkUndoRedo) {
    EditorDocument doc(registry());
    doc.addProcessor("EntryExitPoints", QPointF());
    doc.addProcessor("Raycaster", QPointF());
    ASSERT_TRUE(doc.setProperty("entryExitPoints.camera", "eye=0 0 5"));
    auto& cam = doc.network().findProperty("raycaster.camera");
    std::string original = cam.toString();
    std::string error;
    ASSERT_TRUE(doc.linkProperties("entryExitPoints.camera", "raycaster.camera", &error)) << error;
    EXPECT_EQ(cam.toString(), doc.network().findProperty("entryExitPoints.camera").toString());
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.network().links().empty());
    EXPECT_EQ(cam.toString(), original);
    doc.undoStack()->redo();
    EXPECT_EQ(doc.network().links().size(), 1u);

    EXPECT_FALSE(doc.linkProperties("entryExitPoints.camera", "raycaster.samplingRate", &error));
    EXPECT_NE(error.find("camera"), std::string::npos);

    ASSERT_TRUE(doc.unlinkProperties("raycaster.camera", "entryExitPoints.camera", &error));
    EXPECT_TRUE(doc.network().links().empty());
    doc.undoStack()->undo();
    EXPECT_EQ(doc.network().links().size(), 1u);
}

TEST(EditorDocument, MoveNodeUpdatesMetaDataAndUndoes) {
    EditorDocument doc(registry());
    doc.load(showcase());
    Processor& rc = *doc.network().processor("raycaster");
    QPointF old = *EditorDocument::position(rc);
    doc.moveNodes({{"raycaster", old, QPointF(333.4, -12.6)}});
    EXPECT_EQ(*EditorDocument::position(rc), QPointF(333, -13));
    EXPECT_TRUE(doc.isDirty());
    doc.undoStack()->undo();
    EXPECT_EQ(*EditorDocument::position(rc), old);
    EXPECT_FALSE(doc.isDirty());
}

TEST(EditorDocument, SaveLoadRoundTripKeepsPositionsAndIsByteIdentical) {
    auto dir = tempDir();
    EditorDocument doc(registry());
    auto issues = doc.load(showcase());
    EXPECT_TRUE(issues.empty());
    doc.moveNodes({{"tf", QPointF(200, 0), QPointF(260, 30)}});
    ASSERT_TRUE(doc.setProperty("raycaster.samplingRate", "1.5"));
    auto first = dir / "first.xml";
    doc.save(first);
    EXPECT_FALSE(doc.isDirty());
    EXPECT_EQ(doc.filePath(), std::filesystem::absolute(first));

    EditorDocument again(registry());
    again.load(first);
    EXPECT_EQ(*EditorDocument::position(*again.network().processor("tf")), QPointF(260, 30));
    EXPECT_EQ(*EditorDocument::position(*again.network().processor("writer")), QPointF(100, 360));
    EXPECT_EQ(again.network().findProperty("raycaster.samplingRate").toString(), "1.5");
    auto second = dir / "second.xml";
    again.save(second);
    EXPECT_EQ(readFile(first), readFile(second));
    std::filesystem::remove_all(dir);
}

// Undo puts removed processors, connections and links back where they were in their lists,
// so a network saved after a deletion and its undo is the same file, byte for byte.
TEST(EditorDocument, UndoOfADeletionSavesTheSameFile) {
    auto dir = tempDir();
    EditorDocument doc(registry());
    doc.load(showcase());
    auto before = dir / "before.xml";
    doc.save(before);
    auto savedAgain = [&](const char* name) {
        doc.save(dir / name);
        return readFile(dir / name);
    };
    // Two processors (with five connections and the link) and a connection between others.
    doc.removeSelection({"raycaster", "tf"}, {{"source.volume", "eep.volume"}});
    ASSERT_EQ(doc.network().processor("raycaster"), nullptr);
    ASSERT_EQ(doc.network().connections().size(), 0u);
    doc.undoStack()->undo();
    EXPECT_EQ(savedAgain("selection.xml"), readFile(before));
    // The first processor alone, and a connection and the link, each undone.
    ASSERT_TRUE(doc.removeProcessor("source"));
    doc.undoStack()->undo();
    EXPECT_EQ(savedAgain("first.xml"), readFile(before));
    ASSERT_TRUE(doc.disconnectPorts("source.volume", "eep.volume"));
    ASSERT_TRUE(doc.unlinkProperties("eep.camera", "raycaster.camera"));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_EQ(savedAgain("connection.xml"), readFile(before));
    std::filesystem::remove_all(dir);
}

TEST(EditorDocument, LayoutGivesPositionsToNodesWithoutThem) {
    const char* xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<LucentNetwork version="1">
    <Processor type="VolumeSource" name="a"/>
    <Processor type="EntryExitPoints" name="b"/>
    <Connection from="a.volume" to="b.volume"/>
</LucentNetwork>
)";
    auto dir = tempDir();
    auto file = dir / "nopos.xml";
    std::ofstream(file) << xml;
    EditorDocument doc(registry());
    doc.load(file);
    auto pa = EditorDocument::position(*doc.network().processor("a"));
    auto pb = EditorDocument::position(*doc.network().processor("b"));
    ASSERT_TRUE(pa && pb);
    EXPECT_LT(pa->y(), pb->y());  // sources above their consumers
    EXPECT_FALSE(doc.isDirty());
    std::filesystem::remove_all(dir);
}

TEST(EditorDocument, BadFileThrowsAndKeepsTheCurrentNetwork) {
    EditorDocument doc(registry());
    doc.load(showcase());
    EXPECT_THROW(doc.load("/nonexistent/network.xml"), NetworkLoadError);
    EXPECT_EQ(doc.network().processors().size(), 5u);
}
