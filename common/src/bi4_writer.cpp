#include <cstring>
#include <filesystem>

#include "coast/atomic_file.h"
#include "coast/bi4_file.h"
#include "coast/staged_file_writer.h"

namespace coast::bi4 {

namespace {

constexpr const char* kItemTag = "\nITEM\n";
constexpr const char* kValuesTag = "\nVALUES";
constexpr const char* kArrayTag = "\nARRAY";

uint64_t strSize(const std::string& s) { return 4 + s.size(); }

uint64_t itemDefSize(const Item& it) {
    return strSize(kItemTag) + strSize(it.name) + 4 + 4 + strSize(it.fmtFloat) + strSize(it.fmtDouble) + 4 + 4 + 4;
}

uint64_t valueSize(const Value& v) {
    return strSize(v.name) + 4 + (v.type == DataType::Text ? strSize(v.text) : elementSize(v.type));
}

uint64_t valuesBlockSize(const Item& it) {
    if (!it.hasValuesBlock && it.values.empty()) return 0;
    uint64_t n = strSize(kValuesTag) + 4;
    for (const auto& v : it.values) n += valueSize(v);
    return n;
}

uint64_t arrayDefSize(const Array& a, bool si64) {
    return strSize(kArrayTag) + strSize(a.name) + 4 + 4 + (si64 ? 16 : 8);
}

// Where a container's bytes go: a vector (serialize) or a file through StagedFileWriter (writeFile).
class Out {
public:
    virtual ~Out() = default;
    virtual void put(const void* p, size_t n) = 0;
    void u32(uint32_t v) { put(&v, 4); }
    void i32(int32_t v) { put(&v, 4); }
    void u64(uint64_t v) { put(&v, 8); }
    void str(const std::string& s) { u32(static_cast<uint32_t>(s.size())); put(s.data(), s.size()); }
};

class VectorOut : public Out {
public:
    std::vector<uint8_t> bytes;
    void put(const void* p, size_t n) override {
        auto* c = static_cast<const uint8_t*>(p);
        bytes.insert(bytes.end(), c, c + n);
    }
};

class FileOut : public Out {
public:
    FileOut(AtomicFile& f, PageCache cache) : w_(f, cache) {}
    void put(const void* p, size_t n) override { w_.put(p, n); }
    void finish() { w_.finish(); }

private:
    StagedFileWriter w_;
};

void checkWritable(const Item& it) {
    for (const auto& v : it.values)
        if (!isKnownType(static_cast<int32_t>(v.type)))
            throw UsageError("bi4 writer: value '" + v.name + "' of item '" + it.path + "' has no valid type");
    for (const auto& a : it.arrays) {
        if (!isKnownType(static_cast<int32_t>(a.type)))
            throw UsageError("bi4 writer: array '" + a.name + "' of item '" + it.path + "' has no valid type");
        if (!a.loaded()) throw UsageError("bi4 writer: array '" + a.name + "' of item '" + it.path + "' is not loaded");
        if (a.type != DataType::Text && a.dataSize() != a.count * elementSize(a.type))
            throw UsageError("bi4 writer: array '" + a.name + "' holds " + std::to_string(a.dataSize()) +
                             " bytes for " + std::to_string(a.count) + " elements");
    }
    for (const auto& c : it.children) checkWritable(c);
}

void writeItem(Out& o, const Item& it, bool si64) {
    o.u32(static_cast<uint32_t>(itemDefSize(it)));
    o.str(kItemTag);
    o.str(it.name);
    o.i32(it.hide ? 1 : 0);
    o.i32(it.hideValues ? 1 : 0);
    o.str(it.fmtFloat);
    o.str(it.fmtDouble);
    o.u32(static_cast<uint32_t>(it.arrays.size()));
    o.u32(static_cast<uint32_t>(it.children.size()));
    uint64_t vs = valuesBlockSize(it);
    o.u32(static_cast<uint32_t>(vs));
    if (vs) {
        o.str(kValuesTag);
        o.u32(static_cast<uint32_t>(it.values.size()));
        for (const auto& v : it.values) {
            o.str(v.name);
            o.i32(static_cast<int32_t>(v.type));
            if (v.type == DataType::Text) o.str(v.text);
            else o.put(v.raw.data(), elementSize(v.type));
        }
    }
    for (const auto& a : it.arrays) {
        o.u32(static_cast<uint32_t>(arrayDefSize(a, si64)));
        o.str(kArrayTag);
        o.str(a.name);
        o.i32(a.hide ? 1 : 0);
        o.i32(static_cast<int32_t>(a.type));
        if (si64) { o.u64(a.count); o.u64(a.dataSize()); }
        else { o.u32(static_cast<uint32_t>(a.count)); o.u32(static_cast<uint32_t>(a.dataSize())); }
        auto b = a.bytes();
        o.put(b.data(), b.size());
    }
    for (const auto& c : it.children) writeItem(o, c, si64);
}

void writeHeader(Out& o, const std::string& code, bool si64) {
    uint8_t h[kHeaderSize];
    std::memset(h, ' ', 58);
    std::string title = "#FileJBD " + code;
    std::memcpy(h, title.data(), std::min<size_t>(title.size(), 58));
    h[58] = 0x0A;
    h[59] = 0;
    h[60] = si64 ? 10 : 0;
    h[61] = si64 ? 1 : 0;
    h[62] = h[63] = 0;
    o.put(h, kHeaderSize);
}

bool chooseSi64(const File& f, SizeMode mode) {
    if (mode != SizeMode::Auto) return mode == SizeMode::Bits64;
    uint64_t total = 0;
    for (const auto& it : f.items) total += itemSize(it, false);
    return total >= kSi64Threshold;
}

void writeAll(Out& o, const File& f, bool si64) {
    for (const auto& it : f.items) checkWritable(it);
    writeHeader(o, f.code, si64);
    for (const auto& it : f.items) writeItem(o, it, si64);
}

}  // namespace

uint64_t itemSize(const Item& it, bool si64) {
    uint64_t n = 4 + itemDefSize(it) + valuesBlockSize(it);
    for (const auto& a : it.arrays) n += 4 + arrayDefSize(a, si64) + a.dataSize();
    for (const auto& c : it.children) n += itemSize(c, si64);
    return n;
}

std::vector<uint8_t> serialize(const File& f, SizeMode mode) {
    VectorOut o;
    writeAll(o, f, chooseSi64(f, mode));
    return std::move(o.bytes);
}

void writeFile(const File& f, const std::string& path, SizeMode mode, PageCache cache) {
    bool si64 = chooseSi64(f, mode);
    for (const auto& it : f.items) checkWritable(it);
    AtomicFile af(path);
    FileOut o(af, cache);
    writeAll(o, f, si64);
    o.finish();
    af.commit();
}

void appendItems(const std::string& path, const std::string& code, const std::vector<const Item*>& items) {
    File f;
    bool exists = std::filesystem::exists(path);
    if (exists) {
        f = readFile(path);
        if (f.code != code)
            throw FormatError(path, "header", "cannot append: file code is '" + f.code + "', expected '" + code + "'", 0);
    } else {
        f.code = code;
    }
    for (const Item* it : items) f.items.push_back(*it);
    writeFile(f, path, f.si64 ? SizeMode::Bits64 : SizeMode::Auto);
}

}  // namespace coast::bi4
