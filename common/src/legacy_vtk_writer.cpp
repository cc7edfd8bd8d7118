#include "coast/legacy_vtk_writer.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "coast/atomic_file.h"
#include "coast/staged_file_writer.h"
#include "coast/x86_64_v3.h"

namespace coast {

namespace {

template <class T> T byteSwapped(T v) {
    static_assert(std::endian::native == std::endian::little, "big-endian hosts need no swap; not supported");
    using U = std::conditional_t<sizeof(T) == 1, uint8_t,
                                 std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
    U u;
    std::memcpy(&u, &v, sizeof u);
    if constexpr (sizeof(T) == 2) u = __builtin_bswap16(u);
    if constexpr (sizeof(T) == 4) u = __builtin_bswap32(u);
    if constexpr (sizeof(T) == 8) u = __builtin_bswap64(u);
    T r;
    std::memcpy(&r, &u, sizeof r);
    return r;
}

// n elements of src byte-swapped into dst (any alignment).
template <class T> inline void swapInto(const T* src, size_t n, char* dst) {
    for (size_t i = 0; i < n; ++i) {
        const T v = byteSwapped<T>(src[i]);
        std::memcpy(dst + i * sizeof(T), &v, sizeof(T));
    }
}

// The same loop for x86-64-v3, where one AVX2 shuffle swaps 8 floats (a part's 90 MB cost 12 ms a part on one
// core in the baseline loop); the bytes are the same, chosen by the CPU.
#ifdef COAST_X86_64_V3
template <class T> COAST_X86_64_V3_COPY void swapIntoWide(const T* src, size_t n, char* dst) { swapInto(src, n, dst); }
#endif
template <class T> void swapArray(const T* src, size_t n, char* dst) {
#ifdef COAST_X86_64_V3
    if (hasX86_64V3()) return swapIntoWide(src, n, dst);
#endif
    swapInto(src, n, dst);
}

const char* vtkTypeName(const FieldData& d) {
    switch (d.index()) {
        case 0: return "float";
        case 1: return "unsigned_int";
        case 2: return "int";
        case 3: return "unsigned_short";
        default: return "unsigned_char";
    }
}

// The file's bytes appended to a string.
struct StringSink {
    std::string& out;
    void text(const std::string& s) { out += s; }
    template <class T, class Make> void bigEndian(size_t n, Make&& make, const T* = nullptr) {
        const size_t at = out.size();
        out.resize(at + n * sizeof(T));
        for (size_t i = 0; i < n; ++i) {
            const T v = byteSwapped<T>(make(i));
            std::memcpy(out.data() + at + i * sizeof(T), &v, sizeof(T));
        }
    }
};

// The file's bytes staged for the disk (StagedFileWriter), each array byte-swapped straight into the staging
// buffer.
struct FileSink {
    StagedFileWriter& out;

    void text(const std::string& s) { out.put(s.data(), s.size()); }
    template <class T, class Make> void bigEndian(size_t n, Make&& make, const T* whole = nullptr) {
        for (size_t at = 0; at < n;) {
            size_t available;
            char* p = out.room(available);  // not aligned to T after the text lines
            const size_t m = std::min(available / sizeof(T), n - at);
            if (whole) {
                swapArray(whole + at, m, p);  // an array: in vectors
            } else {
                for (size_t i = 0; i < m; ++i) {
                    const T v = byteSwapped<T>(make(at + i));
                    std::memcpy(p + i * sizeof(T), &v, sizeof(T));
                }
            }
            out.advance(m * sizeof(T));
            at += m;
            if (m == 0) {  // the element straddles the buffers
                const T v = byteSwapped<T>(make(at++));
                out.put(&v, sizeof(T));
            }
        }
    }
};

template <class Sink, class T> void array(Sink& s, const std::vector<T>& v) {
    const T* p = v.data();
    s.template bigEndian<T>(v.size(), [p](size_t i) { return p[i]; }, p);
}

// The one layout of the file, whatever the bytes go to.
template <class Sink> void emit(const PointCloud& c, Sink& s) {
    const size_t np = c.size();
    const std::string n = std::to_string(np);
    s.text("# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS " + n + " float\n");
    if (np == 0) return;
    array(s, c.pos);
    s.text("\nVERTICES " + n + " " + std::to_string(2 * np) + "\n");
    // One vertex per point: the pairs (1, i).
    s.template bigEndian<int32_t>(2 * np, [](size_t k) { return (k & 1) ? static_cast<int32_t>(k >> 1) : int32_t(1); });
    s.text("\n");
    if (c.fields.empty()) return;
    s.text("POINT_DATA " + n + "\n");
    const PointField& first = c.fields.front();
    s.text("SCALARS " + first.name + " " + vtkTypeName(first.data) + (first.components == 3 ? " 3" : "") +
           "\nLOOKUP_TABLE default\n");
    std::visit([&](const auto& v) { array(s, v); }, first.data);
    s.text("\n");
    if (c.fields.size() == 1) return;
    s.text("FIELD FieldData " + std::to_string(c.fields.size() - 1) + "\n");
    for (size_t k = 1; k < c.fields.size(); ++k) {
        const PointField& fd = c.fields[k];
        s.text(fd.name + " " + std::to_string(fd.components) + " " + n + " " + vtkTypeName(fd.data) + "\n");
        std::visit([&](const auto& v) { array(s, v); }, fd.data);
        s.text("\n");
    }
}

}  // namespace

std::string legacyVtkBytes(const PointCloud& c) {
    std::string out;
    out.reserve(c.size() * (12 + 8 + 32) + 512);
    StringSink s{out};
    emit(c, s);
    return out;
}

void writeLegacyVtk(const std::string& path, const PointCloud& cloud, PageCache cache, std::vector<char>* scratch) {
    AtomicFile file(path);
    StagedFileWriter out(file, cache, scratch);
    FileSink s{out};
    emit(cloud, s);
    out.finish();
    file.commit();
}

}  // namespace coast
