#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/fileutil.h"
#include "core/networkxml.h"
#include "tests/unit/testprocessors.h"

using namespace lucent;
using namespace lucent::test;

namespace {

ProcessorRegistry& registry() {
    static ProcessorRegistry r = [] {
        ProcessorRegistry reg;
        registerTestProcessors(reg);
        return reg;
    }();
    return r;
}

const char* kNetwork = R"(<?xml version="1.0" encoding="UTF-8"?>
<LucentNetwork version="1">
    <Settings imageSize="320 240"/>
    <Processor type="NumberSource" name="src">
        <Property id="value" value="0.1"/>
        <MetaData position="10 20" note="kept as written"/>
    </Processor>
    <Processor type="Adder" name="add">
        <Property id="offset" value="0.3333333"/>
    </Processor>
    <Processor type="NumberSink" name="sink"/>
    <Connection from="src.out" to="add.a"/>
    <Connection from="add.sum" to="sink.in"/>
    <Link a="src.camera" b="add.camera"/>
</LucentNetwork>
)";

std::vector<NetworkIssue> issuesOf(const std::string& xml) {
    std::vector<NetworkIssue> issues;
    parseNetwork(xml, "test.xml", registry(), &issues);
    return issues;
}

std::string wrap(const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<LucentNetwork version=\"1\">\n" + body +
           "</LucentNetwork>\n";
}

}  // namespace

TEST(NetworkXmlTest, LoadsEverything) {
    auto net = parseNetwork(kNetwork, "test.xml", registry());
    ASSERT_EQ(net->processors().size(), 3u);
    EXPECT_EQ(net->imageSize(), glm::ivec2(320, 240));
    EXPECT_EQ(static_cast<NumberSource*>(net->processor("src"))->value.get(), 0.1f);
    EXPECT_EQ(net->connections().size(), 2u);
    EXPECT_EQ(net->links().size(), 1u);
    auto& meta = net->processor("src")->metaData();
    ASSERT_EQ(meta.size(), 2u);
    EXPECT_EQ(meta[0], (std::pair<std::string, std::string>{"position", "10 20"}));
    EXPECT_EQ(net->processor("add")->sourceLine(), 8);
}

TEST(NetworkXmlTest, SaveLoadSaveIsByteIdentical) {
    auto net = parseNetwork(kNetwork, "test.xml", registry());
    std::string first = serializeNetwork(*net);
    auto again = parseNetwork(first, "first.xml", registry());
    std::string second = serializeNetwork(*again);
    EXPECT_EQ(first, second);
    EXPECT_NE(first.find("note=\"kept as written\""), std::string::npos);
    EXPECT_NE(first.find("value=\"0.3333333\""), std::string::npos);
}

// Two <MetaData> elements (hand-edited files) merge into the one element saving writes: a key
// given twice keeps its last value, so the editor shows what a save would keep.
TEST(NetworkXmlTest, SeveralMetaDataElementsMergeAsTheyAreSaved) {
    auto net = parseNetwork(wrap(R"(<Processor type="NumberSource" name="src">
        <MetaData position="1 2" note="first"/>
        <MetaData position="3 4" colour="red"/>
    </Processor>
)"),
                            "test.xml", registry());
    auto& meta = net->processor("src")->metaData();
    ASSERT_EQ(meta.size(), 3u);
    EXPECT_EQ(meta[0], (std::pair<std::string, std::string>{"position", "3 4"}));
    EXPECT_EQ(meta[1], (std::pair<std::string, std::string>{"note", "first"}));
    EXPECT_EQ(meta[2], (std::pair<std::string, std::string>{"colour", "red"}));
    std::string saved = serializeNetwork(*net);
    EXPECT_NE(saved.find(R"(<MetaData position="3 4" note="first" colour="red"/>)"), std::string::npos)
        << saved;
    EXPECT_EQ(serializeNetwork(*parseNetwork(saved, "saved.xml", registry())), saved);
}

TEST(NetworkXmlTest, SavingIsAtomicAndLeavesNoTemporaries) {
    auto dir = std::filesystem::temp_directory_path() / ("lucent-xml-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto net = parseNetwork(kNetwork, "test.xml", registry());
    saveNetwork(*net, dir / "net.xml");
    saveNetwork(*net, dir / "net.xml");
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
    auto loaded = loadNetwork(dir / "net.xml", registry());
    EXPECT_EQ(serializeNetwork(*loaded), serializeNetwork(*net));
    EXPECT_THROW(saveNetwork(*net, dir / "missing-folder" / "net.xml"), Error);
    std::filesystem::remove_all(dir);
}

TEST(NetworkXmlTest, MalformedXmlNamesFileAndLine) {
    auto issues = issuesOf("<?xml version=\"1.0\"?>\n<LucentNetwork version=\"1\">\n<Processor\n");
    ASSERT_FALSE(issues.empty());
    EXPECT_EQ(issues[0].file, "test.xml");
    EXPECT_GE(issues[0].line, 3);
    EXPECT_NE(issues[0].str().find("malformed XML"), std::string::npos);
}

TEST(NetworkXmlTest, ErrorsNameTheLine) {
    auto issues = issuesOf(wrap(
        "<Processor type=\"Nope\" name=\"a\"/>\n"                                 // line 3
        "<Processor type=\"NumberSource\" name=\"s\">\n"                          // line 4
        "  <Property id=\"missing\" value=\"1\"/>\n"                              // line 5
        "  <Property id=\"value\" value=\"1000\"/>\n"                             // line 6
        "</Processor>\n"
        "<Processor type=\"TextSource\" name=\"t\"/>\n"                            // line 8
        "<Processor type=\"NumberSink\" name=\"k\"/>\n"                            // line 9
        "<Connection from=\"t.out\" to=\"k.in\"/>\n"                               // line 10
        "<Connection from=\"s.nope\" to=\"k.in\"/>\n"                              // line 11
        "<Link a=\"s.value\" b=\"s.camera\"/>\n"                                   // line 12
        "<Bogus/>\n"));                                                            // line 13
    ASSERT_EQ(issues.size(), 7u);
    EXPECT_EQ(issues[0].line, 3);
    EXPECT_NE(issues[0].message.find("unknown processor type 'Nope'"), std::string::npos);
    EXPECT_NE(issues[0].message.find("NumberSource"), std::string::npos) << "lists known types";
    EXPECT_EQ(issues[1].line, 5);
    EXPECT_NE(issues[1].message.find("no property 'missing'"), std::string::npos);
    EXPECT_EQ(issues[2].line, 6);
    EXPECT_NE(issues[2].message.find("out of range"), std::string::npos);
    EXPECT_EQ(issues[3].line, 10);
    EXPECT_NE(issues[3].message.find("(Text)"), std::string::npos);
    EXPECT_EQ(issues[4].line, 11);
    EXPECT_NE(issues[4].message.find("no port 'nope'"), std::string::npos);
    EXPECT_EQ(issues[5].line, 12);
    EXPECT_NE(issues[5].message.find("property types differ"), std::string::npos);
    EXPECT_EQ(issues[6].line, 13);
}

TEST(NetworkXmlTest, CyclesInFilesAreRefused) {
    auto issues = issuesOf(wrap("<Processor type=\"Adder\" name=\"a\"/>\n"
                                "<Processor type=\"Adder\" name=\"b\"/>\n"
                                "<Connection from=\"a.sum\" to=\"b.a\"/>\n"
                                "<Connection from=\"b.sum\" to=\"a.a\"/>\n"));
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].line, 6);
    EXPECT_NE(issues[0].message.find("cycle"), std::string::npos);
}

TEST(NetworkXmlTest, VersionRootAndAttributesAreChecked) {
    EXPECT_NE(issuesOf("<?xml version=\"1.0\"?><LucentNetwork version=\"99\"/>")[0].message.find(
                  "version 99"),
              std::string::npos);
    EXPECT_NE(issuesOf("<?xml version=\"1.0\"?><Network version=\"1\"/>")[0].message.find(
                  "<LucentNetwork>"),
              std::string::npos);
    EXPECT_NE(issuesOf(wrap("<Processor name=\"x\"/>\n"))[0].message.find("'type'"),
              std::string::npos);
    EXPECT_NE(issuesOf(wrap("<Settings imageSize=\"12.5 10\"/>\n"))[0].message.find("integer"),
              std::string::npos);
    EXPECT_NE(issuesOf(wrap("<Settings imageSize=\"0 10\"/>\n"))[0].message.find("outside"),
              std::string::npos);
    EXPECT_THROW(parseNetwork(wrap("<Processor type=\"Nope\" name=\"x\"/>\n"), "f.xml", registry()),
                 NetworkLoadError);
}

TEST(NetworkXmlTest, MissingFileIsAClearError) {
    try {
        loadNetwork("/nonexistent/net.xml", registry());
        FAIL();
    } catch (const NetworkLoadError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/net.xml"), std::string::npos);
    }
}
