// PartPrefetcher hands out the parts in order whether it reads ahead itself or the caller runs the read.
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

TEST(PartPrefetcher, InOrderInTheBackgroundOrByTheCallersTask) {
    const fs::path dir = test::scratchDir("prefetcher") / "data";
    const auto parts = threeParts(dir);
    ASSERT_EQ(parts.size(), 3u);
    PartPrefetcher background(parts);
    for (uint32_t k = 0; k < 3; ++k) EXPECT_EQ(background.next().pos[0], double(k));
    EXPECT_THROW(background.readAheadTask(), UsageError);

    PartPrefetcher caller(parts, false);
    EXPECT_EQ(caller.next().pos[0], 0.0);
    auto task = caller.readAheadTask();
    ASSERT_TRUE(task);
    task();  // part 1 read here...
    EXPECT_EQ(caller.next().pos[0], 1.0);
    EXPECT_EQ(caller.next().pos[0], 2.0);  // ...part 2 by next() itself, no task having run
    EXPECT_FALSE(caller.readAheadTask());  // nothing after the last part
    EXPECT_THROW(caller.next(), UsageError);
}

TEST(PartPrefetcher, TheReadAheadTaskThrowsTheReadError) {
    const fs::path dir = test::scratchDir("prefetcher_bad") / "data";
    const auto parts = threeParts(dir);
    fs::resize_file(parts[1].path, fs::file_size(parts[1].path) / 2);  // part 1 cut short
    PartPrefetcher caller(parts, false);
    caller.next();
    auto task = caller.readAheadTask();
    EXPECT_THROW(task(), FormatError);
}
