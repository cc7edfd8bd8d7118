// PartPrefetcher hands out the parts in order, read ahead in the background, and a read error at its part.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coast/error.h"
#include "part_prefetcher.h"
#include "part_series.h"
#include "synthetic_data.h"
#include "test_support.h"

using namespace coast;
using namespace coast::post;
namespace fs = std::filesystem;

namespace {

// Three parts whose first particle's x is the part number.
std::vector<PartFileRef> threeParts(const fs::path& dir) {
    for (uint32_t part = 0; part < 3; ++part) {
        test::SyntheticParticles p;
        p.add(double(part), 0, 0);
        p.add(0.5, 0.5, 0.5);
        test::writeSyntheticPart(dir, part, 0.1 * part, 0.01, false, p, part == 0);
    }
    return PartSeries::scan(dir.string()).parts();
}

}  // namespace

TEST(PartPrefetcher, InOrderReadInTheBackground) {
    const fs::path dir = test::scratchDir("prefetcher") / "data";
    const auto parts = threeParts(dir);
    ASSERT_EQ(parts.size(), 3u);
    PartPrefetcher reader(parts);
    for (uint32_t k = 0; k < 3; ++k) EXPECT_EQ(reader.next().pos[0], double(k));
    EXPECT_THROW(reader.next(), UsageError);
}

TEST(PartPrefetcher, AReadErrorSurfacesAtItsPart) {
    const fs::path dir = test::scratchDir("prefetcher_bad") / "data";
    const auto parts = threeParts(dir);
    fs::resize_file(parts[1].path, fs::file_size(parts[1].path) / 2);  // part 1 cut short
    PartPrefetcher reader(parts);
    EXPECT_EQ(reader.next().pos[0], 0.0);
    EXPECT_THROW(reader.next(), FormatError);
    EXPECT_NO_THROW(readAhead((dir / "absent.bi4").string()));  // a hint: the part's own read reports it
}
