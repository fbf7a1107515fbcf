// A claimed output (io::OutputClaims, what the CLI's --out becomes) is checked again when it is
// moved into place: a file or folder that appeared there while the output was written is not
// replaced without leave, and the stage is removed; with leave, or unclaimed, the writers' own
// rules hold.
#include "spanbench/common/output_claims.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"

namespace spanbench {
namespace {

namespace fs = std::filesystem;

class OutputClaims : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("spanbench_claims_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        io::OutputClaims::Clear();
        fs::remove_all(dir_);
    }
    std::string P(const std::string& name) const { return (dir_ / name).string(); }
    static std::string Get(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    bool NoStageLeft() const {
        for (const auto& e : fs::directory_iterator(dir_)) {
            const std::string n = e.path().filename().string();
            if (n.find(".tmp-") != std::string::npos || n.find(".partial-") != std::string::npos) {
                return false;
            }
        }
        return true;
    }
    fs::path dir_;
};

// The DataError message `f` throws ("" when it throws none).
template <class F>
std::string DataErrorOf(F&& f) {
    try {
        f();
    } catch (const io::DataError& e) {
        return e.what();
    }
    return "";
}

TEST_F(OutputClaims, AFileThatAppearedMeanwhileIsNotReplaced) {
    io::OutputClaims::Claim(P("errors.png"), false);
    const std::string stage = io::FileStage(P("errors.png"));
    std::ofstream(stage) << "new";
    std::ofstream(P("errors.png")) << "the user's";  // appears while the output is written
    EXPECT_EQ(DataErrorOf([&] { io::CommitFileStage(stage, P("errors.png")); }),
              P("errors.png") + ": exists; pass --force to replace it");
    EXPECT_EQ(Get(P("errors.png")), "the user's");
    EXPECT_TRUE(NoStageLeft());
    // WriteAtomically refuses it before writing; with leave it replaces it.
    EXPECT_NE(DataErrorOf([&] { io::WriteTextAtomically(P("errors.png"), "new"); }), "");
    io::OutputClaims::Claim(P("errors.png"), true);
    io::WriteTextAtomically(P("errors.png"), "new");
    EXPECT_EQ(Get(P("errors.png")), "new");
    // Another spelling of the same path is the same claim; an unclaimed file keeps the old rule.
    io::OutputClaims::Claim(P("est.tum"), false);
    std::ofstream(P("est.tum")) << "old";
    EXPECT_NE(DataErrorOf([&] { io::WriteTextAtomically(P("./est.tum"), "new"); }), "");
    std::ofstream(P("other.tum")) << "old";
    io::WriteTextAtomically(P("other.tum"), "new");
    EXPECT_EQ(Get(P("other.tum")), "new");
}

TEST_F(OutputClaims, AFolderThatAppearedMeanwhileIsNotReplaced) {
    io::OutputClaims::Claim(P("flight") + "/", false);
    {
        io::StagedDir stage(P("flight"), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new";
        fs::create_directories(dir_ / "flight");  // an earlier run's, finished meanwhile
        std::ofstream(P("flight/meta.yaml")) << "old";
        EXPECT_EQ(DataErrorOf([&] { stage.Commit(); }),
                  P("flight") + ": exists; pass --force to replace it");
    }
    EXPECT_EQ(Get(P("flight/meta.yaml")), "old");
    EXPECT_TRUE(NoStageLeft());
    // Refused at the start too; an empty folder loses nothing and is replaced.
    EXPECT_NE(DataErrorOf([&] { io::StagedDir s(P("flight"), "meta.yaml"); }), "");
    fs::create_directories(dir_ / "empty");
    io::OutputClaims::Claim(P("empty"), false);
    {
        io::StagedDir stage(P("empty"), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new";
        stage.Commit();
    }
    EXPECT_EQ(Get(P("empty/meta.yaml")), "new");
    // With leave (--force), the earlier output is replaced.
    io::OutputClaims::Claim(P("flight"), true);
    {
        io::StagedDir stage(P("flight"), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new";
        stage.Commit();
    }
    EXPECT_EQ(Get(P("flight/meta.yaml")), "new");
    EXPECT_TRUE(NoStageLeft());
    // A claim's own judgement (the CLI's: an earlier output of the same kind, with --force):
    // a user's folder that appeared meanwhile is refused in its words.
    io::OutputClaims::ClaimJudged(P("map"), [](const fs::path& p) {
        return fs::exists(p / "map.yaml") ? "" : "exists and is not a prior map";
    });
    {
        io::StagedDir stage(P("map"), "map.yaml");
        std::ofstream(stage.path() + "/map.yaml") << "new";
        fs::create_directories(dir_ / "map");
        std::ofstream(P("map/notes.txt")) << "keep";
        EXPECT_EQ(DataErrorOf([&] { stage.Commit(); }),
                  P("map") + ": exists and is not a prior map");
    }
    EXPECT_EQ(Get(P("map/notes.txt")), "keep");
    EXPECT_TRUE(NoStageLeft());
}

}  // namespace
}  // namespace spanbench
