#include "coast/legacy_polydata.h"

#include <bit>
#include <cctype>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "coast/atomic_file.h"
#include "coast/error.h"

namespace coast {

namespace {

// The file's bytes with a cursor: words for the text parts, big-endian values for the binary blocks.
class VtkInput {
public:
    explicit VtkInput(const std::string& path) : path_(path) {
        std::ifstream f(path, std::ios::binary);
        if (!f) fail("cannot open the file");
        bytes_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw FormatError(path_, "", what + " (legacy VTK POLYDATA with POINTS and POLYGONS expected)",
                          static_cast<long long>(pos_));
    }
    bool atEnd() {
        skipSpace();
        return pos_ >= bytes_.size();
    }
    std::string line() {
        size_t e = bytes_.find('\n', pos_);
        if (e == std::string::npos) e = bytes_.size();
        std::string s = bytes_.substr(pos_, e - pos_);
        pos_ = std::min(e + 1, bytes_.size());
        if (!s.empty() && s.back() == '\r') s.pop_back();
        return s;
    }
    std::string word() {
        skipSpace();
        size_t b = pos_;
        while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
        if (b == pos_) fail("the file ends early");
        return bytes_.substr(b, pos_ - b);
    }
    long long integer() {
        const std::string w = word();
        char* end = nullptr;
        long long v = std::strtoll(w.c_str(), &end, 10);
        if (*end || v < 0) fail("expected a count, got '" + w + "'");
        return v;
    }
    long long signedInteger() {
        const std::string w = word();
        char* end = nullptr;
        long long v = std::strtoll(w.c_str(), &end, 10);
        if (*end) fail("expected an integer, got '" + w + "'");
        return v;
    }
    double number() {
        const std::string w = word();
        char* end = nullptr;
        double v = std::strtod(w.c_str(), &end);
        if (*end) fail("expected a number, got '" + w + "'");
        return v;
    }
    template <class T>
    T binary() {
        if (pos_ + sizeof(T) > bytes_.size()) fail("the binary data ends early");
        uint8_t b[sizeof(T)];
        std::memcpy(b, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        if constexpr (std::endian::native == std::endian::little)
            for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        T v;
        std::memcpy(&v, b, sizeof(T));
        return v;
    }
    void endOfLine() {  // binary data follows the newline after the section header
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
        if (pos_ < bytes_.size()) ++pos_;
    }
    void skipSpace() {
        while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    }

private:
    std::string path_, bytes_;
    size_t pos_ = 0;
};

// Bytes of one binary value of a legacy VTK type; 0 for a type it cannot hold.
size_t typeSize(const std::string& t) {
    if (t == "unsigned_char" || t == "char" || t == "bit") return t == "bit" ? 0 : 1;
    if (t == "short" || t == "unsigned_short") return 2;
    if (t == "int" || t == "unsigned_int" || t == "float") return 4;
    if (t == "long" || t == "unsigned_long" || t == "double" || t == "vtkIdType") return 8;
    return 0;
}

// One cell array of n tuples; kept when it is int of one component (Mk, ObjId), else read past.
void readCellArray(VtkInput& in, bool binary, const std::string& name, const std::string& type, long long n,
                   int components, PolyData& d) {
    const long long count = n * components;
    const bool isInt = type == "int" && components == 1;
    if (!typeSize(type)) in.fail("cell array '" + name + "' of type '" + type + "'");
    std::vector<int32_t> v;
    if (binary) in.endOfLine();
    for (long long i = 0; i < count; ++i) {
        if (!binary) {
            if (isInt) v.push_back(static_cast<int32_t>(in.signedInteger()));
            else in.number();
        } else if (isInt) {
            v.push_back(in.binary<int32_t>());
        } else {
            for (size_t b = 0; b < typeSize(type); ++b) in.binary<uint8_t>();
        }
    }
    if (isInt) d.cellInts.emplace_back(name, std::move(v));
}

void readCellData(VtkInput& in, bool binary, long long n, PolyData& d) {
    while (!in.atEnd()) {
        const std::string section = in.word();
        if (section == "SCALARS") {
            const std::string name = in.word(), type = in.word();
            std::string next = in.word();
            int comps = 1;
            if (next != "LOOKUP_TABLE") {
                comps = static_cast<int>(std::stol(next));
                next = in.word();
            }
            if (next != "LOOKUP_TABLE") in.fail("SCALARS " + name + ": expected LOOKUP_TABLE");
            in.word();  // the table's name
            readCellArray(in, binary, name, type, n, comps, d);
        } else if (section == "FIELD") {
            in.word();
            const long long arrays = in.integer();
            for (long long a = 0; a < arrays; ++a) {
                const std::string name = in.word();
                const int comps = static_cast<int>(in.integer());
                const long long tuples = in.integer();
                if (tuples != n) in.fail("FIELD array '" + name + "' has " + std::to_string(tuples) + " values for " +
                                         std::to_string(n) + " cells");
                readCellArray(in, binary, name, in.word(), n, comps, d);
            }
        } else if (section == "POINT_DATA") {
            return;
        } else {
            in.fail("unexpected CELL_DATA section '" + section + "'");
        }
    }
}

// Appends big-endian values, as legacy VTK's binary blocks want them.
template <class T>
void putBig(std::string& o, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::little)
        for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    o.append(b, sizeof(T));
}

}  // namespace

PolyData readLegacyPolyData(const std::string& path) {
    VtkInput in(path);
    if (in.line().rfind("# vtk DataFile", 0) != 0) in.fail("the first line is not '# vtk DataFile Version ...'");
    in.line();  // title
    const std::string format = in.word();
    const bool binary = format == "BINARY";
    if (!binary && format != "ASCII") in.fail("expected ASCII or BINARY, got '" + format + "'");
    if (in.word() != "DATASET" || in.word() != "POLYDATA") in.fail("expected DATASET POLYDATA");
    PolyData d;
    bool havePoints = false, havePolygons = false;
    long long cellsSeen = 0;
    while (!in.atEnd()) {
        const std::string section = in.word();
        if (section == "POINTS") {
            const long long n = in.integer();
            const std::string type = in.word();
            if (type != "float" && type != "double") in.fail("POINTS of type '" + type + "' (expected float or double)");
            if (binary) in.endOfLine();
            d.points.resize(static_cast<size_t>(n));
            for (auto& v : d.points)
                for (int a = 0; a < 3; ++a)
                    v[a] = !binary ? in.number() : type == "float" ? double(in.binary<float>()) : in.binary<double>();
            havePoints = true;
        } else if (section == "POLYGONS" || section == "LINES" || section == "VERTICES" ||
                   section == "TRIANGLE_STRIPS") {
            const long long cells = in.integer(), size = in.integer();
            if (section == "TRIANGLE_STRIPS") in.fail("TRIANGLE_STRIPS are not supported");
            if (binary) in.endOfLine();
            long long read = 0;
            for (long long c = 0; c < cells; ++c) {
                const long long k = binary ? in.binary<int32_t>() : in.integer();
                if (k < 0 || read + 1 + k > size) in.fail(section + ": a cell's vertex count runs past the section");
                std::vector<int> ids(static_cast<size_t>(k));
                for (auto& id : ids) {
                    id = binary ? in.binary<int32_t>() : static_cast<int>(in.integer());
                    if (id < 0 || (havePoints && size_t(id) >= d.points.size()))
                        in.fail(section + ": a vertex index out of range");
                }
                read += 1 + k;
                if (section == "POLYGONS") d.polygons.push_back(std::move(ids));  // lines and vertices have no area
            }
            if (read != size) in.fail(section + ": the size does not match its cells");
            cellsSeen += cells;
            havePolygons = havePolygons || section == "POLYGONS";
        } else if (section == "CELL_DATA") {
            const long long n = in.integer();
            if (n != cellsSeen) in.fail("CELL_DATA " + std::to_string(n) + " for " + std::to_string(cellsSeen) + " cells");
            // Cell arrays are kept only when every cell is a polygon (one value per polygon).
            if (size_t(n) == d.polygons.size()) readCellData(in, binary, n, d);
            break;
        } else if (section == "POINT_DATA") {
            break;  // attributes of the points: not part of the shape
        } else {
            in.fail("unexpected section '" + section + "'");
        }
    }
    if (!havePoints || !havePolygons) in.fail("no POINTS or no POLYGONS");
    return d;
}

void writeLegacyPolyData(const std::string& path, const PolyData& d) {
    std::string o = "# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\n";
    o += "POINTS " + std::to_string(d.points.size()) + " float\n";
    for (const auto& p : d.points)
        for (double c : p) putBig(o, static_cast<float>(c));
    o += "\n";
    size_t total = 0;
    for (const auto& poly : d.polygons) total += poly.size() + 1;
    o += "POLYGONS " + std::to_string(d.polygons.size()) + " " + std::to_string(total) + "\n";
    for (const auto& poly : d.polygons) {
        putBig(o, static_cast<int32_t>(poly.size()));
        for (int i : poly) putBig(o, static_cast<int32_t>(i));
    }
    for (size_t a = 0; a < d.cellInts.size(); ++a) {
        const auto& [name, values] = d.cellInts[a];
        const std::string type = a < d.cellIntTypes.size() ? d.cellIntTypes[a] : "int";
        if (type != "int" && type != "unsigned_short" && type != "unsigned_char")
            throw std::invalid_argument("writeLegacyPolyData: cell array " + name + " has unknown type " + type);
        if (a == 0)
            o += "\nCELL_DATA " + std::to_string(d.polygons.size()) + "\nSCALARS " + name + " " + type + "\nLOOKUP_TABLE default\n";
        else
            o += (a == 1 ? "\nFIELD FieldData " + std::to_string(d.cellInts.size() - 1) + "\n" : std::string("\n")) +
                 name + " 1 " + std::to_string(values.size()) + " " + type + "\n";
        for (int32_t v : values) {
            if (type == "int") putBig(o, v);
            else if (type == "unsigned_short") putBig(o, static_cast<uint16_t>(v));
            else o.push_back(static_cast<char>(static_cast<uint8_t>(v)));
        }
    }
    o += "\n";
    writeFileAtomic(path, o);
}

}  // namespace coast
