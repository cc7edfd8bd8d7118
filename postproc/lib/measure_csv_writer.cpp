#include "measure_csv_writer.h"

#include "coast/atomic_file.h"
#include "percent_g.h"

namespace coast::post {

void MeasureSeries::addPart(uint32_t cpart, double time, const std::vector<float>& row) {
    parts.push_back(cpart);
    times.push_back(time);
    values.insert(values.end(), row.begin(), row.end());
}

std::string measureCsvText(const MeasureSeries& s, bool withZ) {
    const char* axisName[] = {"PosX [m]:", "PosY [m]:", "PosZ [m]:"};
    const char* comp[] = {".x", ".y", ".z"};
    const int nc = s.components;
    std::string o;
    o.reserve((s.parts.size() + 4) * (s.points.size() * nc + 2) * 10);  // ~10 characters a number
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
    const size_t row = s.points.size() * nc;
    // A row's numbers are written into a buffer, then appended at once: appending them one by one cost as
    // much as formatting them.
    std::vector<char> line(row * (1 + kPercentGMax) + 2);
    for (size_t r = 0; r < s.parts.size(); ++r) {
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

void writeMeasureCsv(const std::string& path, const MeasureSeries& s, bool withZ) {
    writeFileAtomic(path, measureCsvText(s, withZ));
}

}  // namespace coast::post
