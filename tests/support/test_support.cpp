#include "test_support.h"

#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace coast::test {

namespace fs = std::filesystem;

fs::path referenceDir() {
    fs::path p = fs::path(COAST_SHARED_DIR) / "reference";
    if (const char* env = std::getenv("COAST_SHARED_DIR")) p = fs::path(env) / "reference";
    return fs::is_directory(p) ? p : fs::path();
}

std::string referenceCaseXml(const std::string& name) {
    const fs::path p = referenceDir() / "gencase_examples" / name / (name + ".xml");
    std::ifstream f(p);
    if (!f) throw std::runtime_error("cannot read " + p.string());
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

std::string replacedOnce(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

fs::path coarseDir() { return referenceDir() / "dambreak_coarse"; }
fs::path binaryDir() { return fs::path(COAST_BINARY_DIR); }

std::vector<uint8_t> readBytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read " + p.string());
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& p, const std::vector<uint8_t>& b) {
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

fs::path scratchPath(const std::string& name) {
    // Each test gets its own folder: ctest runs tests of one fixture in parallel, and a shared name raced.
    fs::path p = binaryDir() / "test_scratch";
    if (const auto* t = ::testing::UnitTest::GetInstance()->current_test_info())
        p /= std::string(t->test_suite_name()) + "." + t->name();
    return p / name;
}

fs::path scratchDir(const std::string& name) {
    fs::path p = scratchPath(name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

}  // namespace coast::test
