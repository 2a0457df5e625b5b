#pragma once
// A test program's scratch folder: <temp>/<prefix>-<pid>, removed when the program ends.
// Register it once per program at namespace scope:
//   const auto* const kScratch = ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("x"));
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

namespace m3::test {

class ScratchFiles : public ::testing::Environment {
  public:
    explicit ScratchFiles(const std::string& prefix) {
        root() =
            std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()));
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::remove_all(root(), ignored);
    }
    static std::filesystem::path& root() {
        static std::filesystem::path path;
        return path;
    }
    /// An empty directory `name` in the scratch folder (emptied if it was there).
    static std::filesystem::path freshDir(const std::string& name) {
        const std::filesystem::path dir = root() / name;
        std::error_code ignored;
        std::filesystem::remove_all(dir, ignored);
        std::filesystem::create_directories(dir);
        return dir;
    }
};

inline std::string fileContents(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace m3::test
