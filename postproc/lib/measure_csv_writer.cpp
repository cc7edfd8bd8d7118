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

// The rows of parts r0..r1-1.
std::string rowsText(const MeasureSeries& s, size_t r0, size_t r1) {
    const size_t row = s.points.size() * s.components;
    std::string o;
    o.reserve((r1 - r0) * (row + 2) * 10);  // ~10 characters a number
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
    return o;
}

}  // namespace

std::string measureCsvText(const MeasureSeries& s, bool withZ) { return headerText(s, withZ) + rowsText(s, 0, s.parts.size()); }

void writeMeasureCsv(const std::string& path, const MeasureSeries& s, bool withZ) {
    // The rows in groups formatted on all threads (a 100-part table of 5,000 points is 2 M numbers), written
    // in order.
    const size_t n = s.parts.size();
    const int groups = static_cast<int>(std::min<size_t>(n, size_t(2 * parallelThreads())));
    std::vector<std::string> text(static_cast<size_t>(groups));
    runTasks(groups, parallelThreads(),
             [&](int g) { text[size_t(g)] = rowsText(s, n * size_t(g) / size_t(groups), n * size_t(g + 1) / size_t(groups)); });
    AtomicFile f(path);
    f.write(headerText(s, withZ));
    for (const std::string& t : text) f.write(t);
    f.commit();
}

}  // namespace coast::post
