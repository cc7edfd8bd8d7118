// Reads a <shapeout> file back (legacy binary VTK POLYDATA, big-endian) for the shape tests, parsing
// the layout from its keywords rather than from gencase's writer.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace coast::gencase::test {

struct ShapeVtk {
    std::vector<std::array<float, 3>> points;
    std::vector<std::vector<int32_t>> polygons;
    std::vector<int32_t> mk, objId;
};

inline ShapeVtk readShapeVtk(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot open " + path.string());
    const std::string b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    size_t at = 0;
    auto line = [&]() {  // the next text line (skipping the newline that ends a binary run)
        if (at < b.size() && b[at] == '\n') ++at;
        size_t e = b.find('\n', at);
        if (e == std::string::npos) throw std::runtime_error("truncated VTK " + path.string());
        std::string s = b.substr(at, e - at);
        at = e + 1;
        return s;
    };
    auto be32 = [&]() {
        if (at + 4 > b.size()) throw std::runtime_error("truncated VTK data " + path.string());
        uint32_t v = 0;
        for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
        at += 4;
        return v;
    };
    auto expectWord = [&](const std::string& s, const std::string& word) {
        if (s.rfind(word, 0) != 0) throw std::runtime_error("expected '" + word + "', got '" + s + "'");
        std::istringstream in(s.substr(word.size()));
        std::vector<long long> v;
        long long x;
        while (in >> x) v.push_back(x);
        return v;
    };
    ShapeVtk v;
    for (int h = 0; h < 4; ++h) line();  // version, title, BINARY, DATASET POLYDATA
    auto np = expectWord(line(), "POINTS ");
    for (long long i = 0; i < np.at(0); ++i) {
        std::array<float, 3> p;
        for (auto& c : p) { uint32_t u = be32(); std::memcpy(&c, &u, 4); }
        v.points.push_back(p);
    }
    auto npoly = expectWord(line(), "POLYGONS ");
    for (long long i = 0; i < npoly.at(0); ++i) {
        std::vector<int32_t> poly(be32());
        for (auto& k : poly) k = static_cast<int32_t>(be32());
        v.polygons.push_back(poly);
    }
    expectWord(line(), "CELL_DATA ");
    expectWord(line(), "SCALARS Mk int");
    expectWord(line(), "LOOKUP_TABLE default");
    for (long long i = 0; i < npoly[0]; ++i) v.mk.push_back(static_cast<int32_t>(be32()));
    expectWord(line(), "FIELD FieldData 1");
    expectWord(line(), "ObjId 1 ");
    for (long long i = 0; i < npoly[0]; ++i) v.objId.push_back(static_cast<int32_t>(be32()));
    return v;
}

}  // namespace coast::gencase::test
