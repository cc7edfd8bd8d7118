#include "legacy_vtk_stream.h"

#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "coast/atomic_file.h"
#include "coast/error.h"

namespace coast::post {

namespace {

constexpr size_t kBlock = size_t(1) << 20;  // bytes swapped per write

// Writes to the AtomicFile's descriptor directly: through its FILE every block would be copied once more
// into the stream's buffer. Nothing goes through the FILE itself (empty when commit() flushes it).
class RawOut {
public:
    explicit RawOut(AtomicFile& f) : f_(f), fd_(::fileno(f.stream())) {}
    void write(const void* data, size_t n) {
        const char* p = static_cast<const char*>(data);
        while (n > 0) {
            const ssize_t w = ::write(fd_, p, n);
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) throw FormatError(f_.path(), "", std::string("write failed: ") + std::strerror(errno));
            p += w;
            n -= static_cast<size_t>(w);
        }
    }
    void write(const std::string& s) { write(s.data(), s.size()); }

private:
    AtomicFile& f_;
    int fd_;
};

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

// Writes n values big-endian, `make(i)` giving value i, through `scratch` in blocks of kBlock bytes.
template <class T, class Make> void writeBigEndian(RawOut& f, std::vector<char>& scratch, size_t n, Make&& make) {
    const size_t per = kBlock / sizeof(T);
    if (scratch.size() < kBlock) scratch.resize(kBlock);
    T* buf = reinterpret_cast<T*>(scratch.data());
    for (size_t at = 0; at < n; at += per) {
        const size_t m = std::min(per, n - at);
        for (size_t i = 0; i < m; ++i) buf[i] = byteSwapped<T>(make(at + i));
        f.write(buf, m * sizeof(T));
    }
}

template <class T> void writeArray(RawOut& f, std::vector<char>& scratch, const std::vector<T>& v) {
    if constexpr (sizeof(T) == 1) {
        f.write(v.data(), v.size());  // bytes need no swap
    } else {
        const T* p = v.data();
        writeBigEndian<T>(f, scratch, v.size(), [p](size_t i) { return p[i]; });
    }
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

}  // namespace

void writeLegacyVtkStreamed(const std::string& path, const PointCloud& c, std::vector<char>& scratch) {
    const size_t np = c.size();
    const std::string n = std::to_string(np);
    AtomicFile file(path);
    RawOut f(file);
    f.write("# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS " + n + " float\n");
    if (np > 0) {
        writeArray(f, scratch, c.pos);
        f.write("\nVERTICES " + n + " " + std::to_string(2 * np) + "\n");
        // One vertex per point: the pairs (1, i).
        writeBigEndian<int32_t>(f, scratch, 2 * np,
                                [](size_t k) { return (k & 1) ? static_cast<int32_t>(k >> 1) : int32_t(1); });
        f.write("\n");
        if (!c.fields.empty()) {
            f.write("POINT_DATA " + n + "\n");
            const PointField& first = c.fields.front();
            f.write("SCALARS " + first.name + " " + vtkTypeName(first.data) + (first.components == 3 ? " 3" : "") +
                    "\nLOOKUP_TABLE default\n");
            std::visit([&](const auto& v) { writeArray(f, scratch, v); }, first.data);
            f.write("\n");
            if (c.fields.size() > 1) {
                f.write("FIELD FieldData " + std::to_string(c.fields.size() - 1) + "\n");
                for (size_t k = 1; k < c.fields.size(); ++k) {
                    const PointField& fd = c.fields[k];
                    f.write(fd.name + " " + std::to_string(fd.components) + " " + n + " " + vtkTypeName(fd.data) + "\n");
                    std::visit([&](const auto& v) { writeArray(f, scratch, v); }, fd.data);
                    f.write("\n");
                }
            }
        }
    }
    file.commit();
}

}  // namespace coast::post
