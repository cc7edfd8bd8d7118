#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace coast::test {

// ../shared/reference, or empty when that folder is absent (tests then skip).
std::filesystem::path referenceDir();
std::filesystem::path coarseDir();  // reference/dambreak_coarse
std::filesystem::path binaryDir();
std::vector<uint8_t> readBytes(const std::filesystem::path& p);
void writeBytes(const std::filesystem::path& p, const std::vector<uint8_t>& b);
// A fresh, empty folder under build/test_scratch/<Suite.Test>/ (the suite and test that is running).
std::filesystem::path scratchDir(const std::string& name);
// The folder scratchDir(name) gives in the running test, left as it is.
std::filesystem::path scratchPath(const std::string& name);
// The text of the real GenCase's Case.xml of the corpus example `name` (reference/gencase_examples/name/name.xml).
std::string referenceCaseXml(const std::string& name);
// text with its first `from` replaced by `to`; a test failure where `from` is not there.
std::string replacedOnce(std::string text, const std::string& from, const std::string& to);

}  // namespace coast::test

#define COAST_REQUIRE_REFERENCE()                                                            \
    do {                                                                                     \
        if (coast::test::referenceDir().empty()) GTEST_SKIP() << "../shared/reference absent"; \
    } while (0)
