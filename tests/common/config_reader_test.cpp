// The one validation layer of every config loader: non-finite numbers, invalid UTF-8, control
// characters, names that are not ids and duplicate keys are bad input naming file, line and key;
// so are empty files, alias bombs, alias cycles and nesting deeper than 64 levels.
#include "spanbench/common/config_reader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace spanbench::config {
namespace {

std::string ErrorOf(const std::string& yaml, const std::string& key) {
    try {
        Reader r = Reader::FromString(yaml, "f.yaml");
        if (key == "name" || key == "text") {
            std::string s;
            r.Optional(key, &s);
        } else if (key == "names") {
            std::vector<std::string> v;
            r.Optional(key, &v);
        } else if (key == "list") {
            std::vector<double> v;
            r.Optional(key, &v);
        } else {
            double x = 0;
            r.Optional(key, &x);
        }
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(ConfigReader, NonFiniteNumbersAreRefused) {
    EXPECT_EQ(ErrorOf("a: 1\nheading_deg: .nan\n", "heading_deg"),
              "f.yaml:2: heading_deg: not a finite number");
    EXPECT_EQ(ErrorOf("heading_deg: -.inf\n", "heading_deg"),
              "f.yaml:1: heading_deg: not a finite number");
    EXPECT_EQ(ErrorOf("list: [1, .nan, 3]\n", "list"), "f.yaml:1: list: not a finite number");
    EXPECT_EQ(ErrorOf("heading_deg: 1e300\n", "heading_deg"), "");  // finite: ranges are per key
}

TEST(ConfigReader, InvalidUtf8AndControlCharactersAreRefused) {
    EXPECT_EQ(ErrorOf("text: \"caf\xc3\xa9 au lait\"\n", "text"), "");
    EXPECT_EQ(ErrorOf("text: \"bad\xff\"\n", "text"), "f.yaml:1: text: not valid UTF-8 text");
    EXPECT_EQ(ErrorOf("text: \"\xc3\"\n", "text"), "f.yaml:1: text: not valid UTF-8 text");
    EXPECT_EQ(ErrorOf("text: \"a\\tb\"\n", "text"), "f.yaml:1: text: control character in text");
    EXPECT_EQ(ErrorOf("names: [ok, \"x\\ny\"]\n", "names"),
              "f.yaml:1: names: control character in text");
    EXPECT_EQ(ErrorOf("names: [ok, \"\xfe\"]\n", "names"), "f.yaml:1: names: not valid UTF-8 text");
}

TEST(ConfigReader, MessagesQuotingTheInputStayOneLine) {
    // Found by fuzz_config (tests/fuzz/config/found_escape_newline_in_message): yaml-cpp
    // quotes the bad escape character, here a newline.
    const std::string e = ErrorOf(std::string("\0\0\0\0\0\0\0\nro", 10), "a");
    EXPECT_EQ(e, "f.yaml:2: YAML syntax error: unknown escape character: \\x0a");
    EXPECT_EQ(io::DataError("f", 3, "bad 'a\tb\x01'").what(),
              std::string("f:3: bad 'a\\x09b\\x01'"));
}

TEST(ConfigReader, EveryNameIsAnId) {
    EXPECT_EQ(ErrorOf("name: fast_30-kmh\n", "name"), "");
    const std::string id = "not an id: 1 to 64 letters, digits, '_' or '-'";
    EXPECT_EQ(ErrorOf("name: \"caf\xc3\xa9\"\n", "name"), "f.yaml:1: name: " + id);
    EXPECT_EQ(ErrorOf("name: ../up\n", "name"), "f.yaml:1: name: " + id);
    EXPECT_EQ(ErrorOf("name: a b\n", "name"), "f.yaml:1: name: " + id);
    EXPECT_EQ(ErrorOf("name: \"\"\n", "name"), "f.yaml:1: name: " + id);
    EXPECT_EQ(ErrorOf("name: " + std::string(64, 'x') + "\n", "name"), "");
    EXPECT_EQ(ErrorOf("name: " + std::string(65, 'x') + "\n", "name"), "f.yaml:1: name: " + id);
}

// The message of the ConfigError FromFile(path) throws.
std::string FileErrorOf(const std::string& path) {
    try {
        Reader::FromFile(path);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(ConfigReader, FifoDirectoryAndDeviceConfigsAreRefusedWithoutReading) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("spanbench_cfg_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string fifo = (dir / "fifo.yaml").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(FileErrorOf(fifo), fifo + ":0: not a regular file");  // opening it would block
    EXPECT_EQ(FileErrorOf(dir.string()), dir.string() + ":0: is a directory, not a file");
    EXPECT_EQ(FileErrorOf("/dev/zero"), "/dev/zero:0: not a regular file");
    EXPECT_EQ(FileErrorOf((dir / "none.yaml").string()),
              (dir / "none.yaml").string() + ":0: no such file");
    std::filesystem::remove_all(dir);
}

TEST(ConfigReader, DuplicateKeysAreRefusedAtAnyDepth) {
    EXPECT_EQ(ErrorOf("speed_kmh: 20\nx: 1\nspeed_kmh: 45\n", "speed_kmh"),
              "f.yaml:3: speed_kmh: duplicate key (first at line 1)");
    EXPECT_EQ(ErrorOf("faults:\n  rate: 1\n  rate: 2\n", "x"),
              "f.yaml:3: faults.rate: duplicate key (first at line 2)");
    EXPECT_EQ(ErrorOf("runs:\n  - {a: 1, a: 2}\n", "x"),
              "f.yaml:2: runs[0].a: duplicate key (first at line 2)");
    // Found by fuzz_config: a key that is a list was a yaml-cpp exception (exit 1).
    EXPECT_EQ(ErrorOf("name: x\n? [b, c]\n: 3\n", "x"), "f.yaml:2: a key must be a plain scalar");
    EXPECT_EQ(ErrorOf("faults:\n  ? {a: 1}\n  : 2\n", "x"),
              "f.yaml:2: faults: a key must be a plain scalar");
}

// Ten levels of ten aliases each of the level before: 1 KB of text, 10^10 nodes expanded.
std::string AliasBomb() {
    std::string y = "name: bomb\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 10; ++i) {
        y += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) y += (k ? ", *a" : "*a") + std::to_string(i - 1);
        y += "]\n";
    }
    return y;
}

TEST(ConfigReader, AliasBombIsRefusedAtOnceNamingLineAndKey) {
    const std::string bomb = AliasBomb();
    ASSERT_LT(bomb.size(), 1024u);
    const auto dir =
        std::filesystem::temp_directory_path() / ("spanbench_bomb_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "bomb.yaml").string();
    std::ofstream(file) << bomb;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = FileErrorOf(file);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 1.0);
    // Level 5 holds 10^5 nodes per item: its 8th alias passes the 10^6-node budget.
    EXPECT_EQ(e, file +
                     ":7: a5[7]: more than 1000000 YAML nodes with every alias expanded (an "
                     "alias bomb?)");
    std::filesystem::remove_all(dir);
    // Aliases within the budget still load, each expanded.
    Reader r = Reader::FromString("base: &b {speed_kmh: 20}\nfaults: *b\nlist: [*b, *b]\n");
    EXPECT_EQ(r.Child("faults").node()["speed_kmh"].as<int>(), 20);
    // An alias inside the node it names is a cycle that no walk would finish.
    EXPECT_EQ(ErrorOf("a: &x {b: 1, c: *x}\n", "x"),
              "f.yaml:1: a.c: an alias inside the node it names (a cycle)");
}

TEST(ConfigReader, NestingDeeperThan64LevelsNamesTheDepth) {
    // 20 000 levels were yaml-cpp's "bad file"; the check stops at level 65, at once.
    const std::string deep = "x: " + std::string(20000, '[') + std::string(20000, ']') + "\n";
    const std::string e = ErrorOf(deep, "x");
    EXPECT_EQ(e.rfind("f.yaml:1: x", 0), 0u) << e;
    EXPECT_NE(e.find("nested 65 levels deep; at most 64 mappings and sequences may nest"),
              std::string::npos)
        << e;
    std::string block;  // mappings: the key path names where
    for (int i = 0; i < 64; ++i) block += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
    EXPECT_EQ(ErrorOf(block, "x"), "");  // 64 levels: the root and 63 nested mappings, null leaf
    block += std::string(128, ' ') + "k64: {a: 1}\n";
    const std::string m = ErrorOf(block, "x");
    EXPECT_NE(m.find("f.yaml:65: k0.k1.k2."), std::string::npos) << m;
    EXPECT_NE(m.find(".k62.k63: nested 65 levels deep"), std::string::npos) << m;
}

TEST(ConfigReader, AnEmptyFileIsRefusedNotAllDefaults) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("spanbench_empty_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const std::string text : {"", "\n", "# only a comment\n", "---\n...\n"}) {
        const std::string file = (dir / "empty.yaml").string();
        std::ofstream(file) << text;
        EXPECT_EQ(FileErrorOf(file), file + ":1: empty file: no settings in it") << text;
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spanbench::config
