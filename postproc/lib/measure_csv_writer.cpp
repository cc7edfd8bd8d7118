#include "measure_csv_writer.h"

#include <algorithm>

#include "coast/atomic_file.h"
#include "parallel_tasks.h"
#include "percent_g.h"

namespace coast::post {

void MeasureSeries::addPart(uint32_t cpart, double time, const std::vector<float>& row) {
    parts.push_back(cpart);
    times.push_back(time);
    values.insert(values.end(), row.begin(), row.end());
}

namespace {

// The three position rows (two without z) and the header row.
std::string headerText(const MeasureSeries& s, bool withZ) {
    const char* axisName[] = {"PosX [m]:", "PosY [m]:", "PosZ [m]:"};
    const char* comp[] = {".x", ".y", ".z"};
    const int nc = s.components;
    std::string o;
    for (int a = 0; a < (withZ ? 3 : 2); ++a) {
        o.append(" ;").append(axisName[a]);
        for (const auto& p : s.points)
            for (int c = 0; c < nc; ++c) {
                o += ';';
                appendPercentG(o, p[a]);
            }
        o += "\r\n";
    }
    o += "Part;Time [s]";
    for (size_t i = 0; i < s.points.size(); ++i)
        for (int c = 0; c < nc; ++c) o.append(";").append(s.label).append(nc == 3 ? comp[c] : "").append("_").append(std::to_string(i));
    o += "\r\n";
    return o;
}

// Appends the rows of parts r0..r1-1 to o.
void appendRows(std::string& o, const MeasureSeries& s, size_t r0, size_t r1) {
    const size_t row = s.points.size() * s.components;
    o.reserve(o.size() + (r1 - r0) * (row + 2) * 10);  // ~10 characters a number
    // A row's numbers are written into a buffer, then appended at once: appending them one by one cost as
    // much as formatting them.
    std::vector<char> line(row * (1 + kPercentGMax) + 2);
    for (size_t r = r0; r < r1; ++r) {
        o.append(std::to_string(s.parts[r])).append(";");
        appendPercentG(o, s.times[r]);
        char* p = line.data();
        for (size_t k = 0; k < row; ++k) {
            *p++ = ';';
            p = writePercentG(p, s.values[r * row + k]);
        }
        *p++ = '\r';
        *p++ = '\n';
        o.append(line.data(), p);
    }
}

}  // namespace

std::string measureCsvText(const MeasureSeries& s, bool withZ) {
    std::string o = headerText(s, withZ);
    appendRows(o, s, 0, s.parts.size());
    return o;
}

void writeMeasureCsv(const std::string& path, const MeasureSeries& s, bool withZ) {
    // A few rows at a time, one group of them per thread (a 100-part table of 5,000 points is 2 M numbers),
    // written in order through buffers kept from block to block: the whole text at once cost its fresh
    // pages' faults, tens of milliseconds on this VM.
    AtomicFile f(path);
    f.write(headerText(s, withZ));
    const size_t n = s.parts.size(), threads = size_t(parallelThreads()), perGroup = 4;
    std::vector<std::string> text(threads);
    for (size_t r0 = 0; r0 < n; r0 += threads * perGroup) {
        const size_t r1 = std::min(n, r0 + threads * perGroup);
        const int groups = static_cast<int>((r1 - r0 + perGroup - 1) / perGroup);
        runTasks(groups, static_cast<int>(threads), [&](int g) {
            std::string& t = text[size_t(g)];
            t.clear();
            appendRows(t, s, r0 + size_t(g) * perGroup, std::min(r1, r0 + size_t(g + 1) * perGroup));
        });
        for (int g = 0; g < groups; ++g) f.write(text[size_t(g)]);
    }
    f.commit();
}

}  // namespace coast::post
