// Writing outputs safely (issue 8): an output is never written through a link planted at its
// name and never left half written; a record directory is held by one run at a time, an
// earlier record in it is refused or (asked to) replaced whole.
#include "core/records/OutputFiles.hpp"
#include "tests/core/ScratchFiles.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace m3::records {
namespace {

namespace fs = std::filesystem;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new m3::test::ScratchFiles("m3-output-files-test"));
using m3::test::ScratchFiles;

void put(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

const std::vector<std::string> kNames = {"run.sqlite", "plot.png", "summary.json"};

TEST(AtomicFile, ReplacesAPlantedLinkInsteadOfWritingThroughIt) {
    const fs::path dir = ScratchFiles::freshDir("link");
    put(dir / "victim", "victim");
    fs::create_symlink(dir / "victim", dir / "out.csv");
    fs::create_symlink(dir / "nowhere", dir / "dangling.csv");
    writeFileAtomically(dir / "out.csv", "time_s\n1\n");
    writeFileAtomically(dir / "dangling.csv", "time_s\n2\n");
    EXPECT_EQ(m3::test::fileContents(dir / "victim"), "victim");
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "nowhere")));
    EXPECT_FALSE(fs::is_symlink(dir / "out.csv"));
    EXPECT_EQ(m3::test::fileContents(dir / "out.csv"), "time_s\n1\n");
    EXPECT_EQ(m3::test::fileContents(dir / "dangling.csv"), "time_s\n2\n");
    // No temporary left behind: victim, out.csv, dangling.csv.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
}

TEST(AtomicFile, WithoutCommitTheOldFileStays) {
    const fs::path dir = ScratchFiles::freshDir("uncommitted");
    put(dir / "out.csv", "old");
    {
        AtomicFile file(dir / "out.csv");
        file.stream() << std::string(200000, 'x');  // past the buffer: written to the temporary
        EXPECT_TRUE(fs::exists(file.temporary()));
    }  // e.g. an exception: no commit()
    EXPECT_EQ(m3::test::fileContents(dir / "out.csv"), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    AtomicFile file(dir / "out.csv");
    file.stream() << std::string(200000, 'y');
    file.commit();
    EXPECT_EQ(m3::test::fileContents(dir / "out.csv"), std::string(200000, 'y'));
}

TEST(RecordDirectory, OneRunAtATimeEvenWithinAProcess) {
    const fs::path dir = ScratchFiles::freshDir("lock");
    {
        RecordDirectory first(dir, kNames, false);
        try {
            RecordDirectory second(dir, kNames, true);
            FAIL() << "a second run took a directory in use";
        } catch (const OutputRefused& e) {
            EXPECT_EQ(e.why, OutputRefused::Why::InUse);
            EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())),
                      std::string::npos)
                << e.what();
        }
    }
    RecordDirectory again(dir, kNames, false);  // free once the first is gone
}

TEST(RecordDirectory, AnEarlierRecordIsRefusedOrReplacedWhole) {
    const fs::path dir = ScratchFiles::freshDir("earlier");
    {
        RecordDirectory run(dir, kNames, false);
        put(run.staged("run.sqlite"), "first record");
        put(run.staged("plot.png"), "first plot");
        put(run.staged("summary.json"), "first summary");
        // Nothing in place before publish().
        EXPECT_FALSE(fs::exists(dir / "run.sqlite"));
        run.publish();
    }
    EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"), "first record");
    try {
        RecordDirectory refused(dir, kNames, false);
        FAIL() << "an earlier record was not noticed";
    } catch (const OutputRefused& e) {
        EXPECT_EQ(e.why, OutputRefused::Why::HoldsRecord);
        EXPECT_NE(std::string(e.what()).find("run.sqlite"), std::string::npos) << e.what();
    }
    EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"), "first record");
    {
        RecordDirectory run(dir, kNames, true);
        put(run.staged("run.sqlite"), "second record");
        put(run.staged("summary.json"), "second summary");  // no plot this time
        EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"),
                  "first record");  // replaced only at the end
        run.publish();
    }
    EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"), "second record");
    EXPECT_EQ(m3::test::fileContents(dir / "summary.json"), "second summary");
    EXPECT_FALSE(fs::exists(dir / "plot.png")) << "a file of the earlier record was left mixed in";
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        EXPECT_TRUE(e.path().filename() == ".m3-run.lock" || e.path().filename() == "run.sqlite" ||
                    e.path().filename() == "summary.json")
            << e.path();
}

TEST(RecordDirectory, AnUnfinishedRunCountsAsARecordAnEmptyFolderDoesNot) {
    const fs::path dir = ScratchFiles::freshDir("unfinished");
    {
        RecordDirectory killed(dir, kNames, false);
        put(killed.staged("run.sqlite"), "what the killed run committed");
    }  // not published: the folder stays, as after SIGKILL
    EXPECT_THROW(RecordDirectory(dir, kNames, false), OutputRefused);
    {
        RecordDirectory run(dir, kNames, true);
        put(run.staged("run.sqlite"), "new");
        run.publish();
    }
    EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"), "new");
    fs::create_directory(dir / "unfinished-run-empty1");  // killed before it wrote anything
    fs::remove(dir / "run.sqlite");
    {
        RecordDirectory run(dir, kNames, false);
        put(run.staged("run.sqlite"), "newer");
        run.publish();
    }
    EXPECT_FALSE(fs::exists(dir / "unfinished-run-empty1"));
}

TEST(RecordDirectory, PlantedLinksAreReplacedNotFollowed) {
    const fs::path dir = ScratchFiles::freshDir("planted");
    put(dir / "victim", "victim");
    fs::create_symlink(dir / "victim", dir / "run.sqlite");
    EXPECT_THROW(RecordDirectory(dir, kNames, false), OutputRefused);  // a link is a record
    {
        RecordDirectory run(dir, kNames, true);
        put(run.staged("run.sqlite"), "record");
        run.publish();
    }
    EXPECT_EQ(m3::test::fileContents(dir / "victim"), "victim");
    EXPECT_FALSE(fs::is_symlink(dir / "run.sqlite"));
    EXPECT_EQ(m3::test::fileContents(dir / "run.sqlite"), "record");
    // A link where the lock must be.
    const fs::path other = ScratchFiles::freshDir("planted-lock");
    fs::create_symlink(dir / "victim", other / ".m3-run.lock");
    try {
        RecordDirectory run(other, kNames, true);
        FAIL() << "the lock file was a link";
    } catch (const OutputRefused& e) {
        EXPECT_EQ(e.why, OutputRefused::Why::Unsafe);
    }
    EXPECT_EQ(m3::test::fileContents(dir / "victim"), "victim");
    // A name planted during the run (no overwrite asked): not replaced, the record kept.
    const fs::path late = ScratchFiles::freshDir("late");
    RecordDirectory run(late, kNames, false);
    put(run.staged("run.sqlite"), "record");
    fs::create_symlink(dir / "victim", late / "run.sqlite");
    EXPECT_THROW(run.publish(), OutputRefused);
    EXPECT_EQ(m3::test::fileContents(run.staged("run.sqlite")), "record");
    EXPECT_EQ(m3::test::fileContents(dir / "victim"), "victim");
}

}  // namespace
}  // namespace m3::records
