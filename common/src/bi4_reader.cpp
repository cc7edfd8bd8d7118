#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "coast/bi4_file.h"

namespace coast::bi4 {

namespace {

class FileSource : public ByteSource {
public:
    explicit FileSource(std::string path) : path_(std::move(path)) {
        fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) throw FormatError(path_, "", std::string("cannot open: ") + std::strerror(errno));
        struct stat st {};
        if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd_);
            throw FormatError(path_, "", "not a regular file");
        }
        size_ = static_cast<uint64_t>(st.st_size);
    }
    ~FileSource() override { ::close(fd_); }
    uint64_t size() const override { return size_; }
    const std::string& name() const override { return path_; }
    void readAt(uint64_t offset, void* dst, size_t n) const override {
        auto* out = static_cast<char*>(dst);
        while (n > 0) {
            ssize_t r = ::pread(fd_, out, n, static_cast<off_t>(offset));
            if (r < 0 && errno == EINTR) continue;
            if (r <= 0) throw FormatError(path_, "", "read failed", static_cast<int64_t>(offset));
            out += r;
            offset += static_cast<uint64_t>(r);
            n -= static_cast<size_t>(r);
        }
    }

private:
    std::string path_;
    int fd_ = -1;
    uint64_t size_ = 0;
};

class MemorySource : public ByteSource {
public:
    MemorySource(std::vector<uint8_t> b, std::string n) : bytes_(std::move(b)), name_(std::move(n)) {}
    uint64_t size() const override { return bytes_.size(); }
    const std::string& name() const override { return name_; }
    void readAt(uint64_t offset, void* dst, size_t n) const override {
        if (n) std::memcpy(dst, bytes_.data() + offset, n);
    }

private:
    std::vector<uint8_t> bytes_;
    std::string name_;
};

const std::string kItemTag = "\nITEM\n";
const std::string kValuesTag = "\nVALUES";
const std::string kArrayTag = "\nARRAY";
constexpr int kMaxDepth = 64;

// Decodes one block already read into memory; every error carries the absolute file offset.
class Cursor {
public:
    Cursor(const std::vector<uint8_t>& b, uint64_t base, const std::string& file, std::string where)
        : b_(b), base_(base), file_(file), where_(std::move(where)) {}

    uint32_t u32() { uint32_t v; take(&v, 4, "a 32-bit integer"); return v; }
    int32_t i32() { int32_t v; take(&v, 4, "a 32-bit integer"); return v; }
    uint64_t u64() { uint64_t v; take(&v, 8, "a 64-bit integer"); return v; }
    std::string str(const char* what) {
        uint64_t at = offset();
        uint32_t n = u32();
        if (n > remaining()) fail(std::string(what) + " of length " + std::to_string(n) + " runs past its block", at);
        std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    void expectTag(const std::string& tag, const char* what) {
        uint64_t at = offset();
        if (str(what) != tag) fail(std::string("bad ") + what + " (corrupt file or wrong byte order)", at);
    }
    void take(void* dst, size_t n, const char* what) {
        if (n > remaining()) fail(std::string("truncated block: expected ") + what, offset());
        std::memcpy(dst, b_.data() + pos_, n);
        pos_ += n;
    }
    size_t remaining() const { return b_.size() - pos_; }
    uint64_t offset() const { return base_ + pos_; }
    void setWhere(std::string w) { where_ = std::move(w); }
    [[noreturn]] void fail(const std::string& what, uint64_t at) const {
        throw FormatError(file_, where_, what, static_cast<int64_t>(at));
    }

private:
    const std::vector<uint8_t>& b_;
    size_t pos_ = 0;
    uint64_t base_;
    const std::string& file_;
    std::string where_;
};

class TreeParser {
public:
    TreeParser(const ByteSource& src, bool si64) : src_(src), si64_(si64) {}

    Item parseItem(uint64_t& pos, const std::string& parentPath, int depth) {
        const std::string& file = src_.name();
        std::string where = parentPath.empty() ? "item at top level" : "child item of '" + parentPath + "'";
        if (depth > kMaxDepth) throw FormatError(file, where, "items nested too deeply", static_cast<int64_t>(pos));
        uint32_t defsize = readU32(pos, where, "item definition size");
        std::vector<uint8_t> def = readBlock(pos, defsize, where, "item definition");
        Cursor c(def, pos - defsize, file, where);
        c.expectTag(kItemTag, "item tag");
        Item it;
        it.name = c.str("item name");
        it.path = parentPath.empty() ? it.name : parentPath + "/" + it.name;
        it.origin = file;
        c.setWhere("item '" + it.path + "'");
        it.hide = c.i32() != 0;
        it.hideValues = c.i32() != 0;
        it.fmtFloat = c.str("float format");
        it.fmtDouble = c.str("double format");
        uint32_t narrays = c.u32();
        uint32_t nitems = c.u32();
        uint32_t valsize = c.u32();
        if (c.remaining() != 0) c.fail("item definition size does not match its fields", c.offset());
        where = "item '" + it.path + "'";
        it.hasValuesBlock = valsize > 0;
        if (valsize > 0) parseValues(it, pos, valsize, where);
        for (uint32_t i = 0; i < narrays; ++i) it.arrays.push_back(parseArray(pos, where));
        for (uint32_t i = 0; i < nitems; ++i) it.children.push_back(parseItem(pos, it.path, depth + 1));
        return it;
    }

private:
    uint32_t readU32(uint64_t& pos, const std::string& where, const char* what) {
        if (src_.size() < pos + 4)
            throw FormatError(src_.name(), where, std::string("file ends before the ") + what,
                              static_cast<int64_t>(pos));
        uint32_t v;
        src_.readAt(pos, &v, 4);
        pos += 4;
        return v;
    }

    std::vector<uint8_t> readBlock(uint64_t& pos, uint64_t n, const std::string& where, const char* what) {
        if (n > src_.size() - pos)
            throw FormatError(src_.name(), where,
                              std::string(what) + " of " + std::to_string(n) + " bytes is larger than the " +
                                  std::to_string(src_.size() - pos) + " bytes left in the file",
                              static_cast<int64_t>(pos));
        std::vector<uint8_t> b(n);
        src_.readAt(pos, b.data(), n);
        pos += n;
        return b;
    }

    void parseValues(Item& it, uint64_t& pos, uint32_t valsize, const std::string& where) {
        std::vector<uint8_t> blk = readBlock(pos, valsize, where, "values block");
        Cursor c(blk, pos - valsize, src_.name(), where);
        c.expectTag(kValuesTag, "values tag");
        uint32_t nvalues = c.u32();
        for (uint32_t i = 0; i < nvalues; ++i) {
            uint64_t at = c.offset();
            Value v;
            v.name = c.str("value name");
            c.setWhere(where + " value '" + v.name + "'");
            int32_t code = c.i32();
            if (!isKnownType(code)) c.fail("unknown type code " + std::to_string(code), at);
            v.type = static_cast<DataType>(code);
            if (v.type == DataType::Text) v.text = c.str("text value");
            else c.take(v.raw.data(), elementSize(v.type), typeName(v.type));
            it.values.push_back(std::move(v));
            c.setWhere(where);
        }
        if (c.remaining() != 0) c.fail("values block size does not match its values", c.offset());
    }

    Array parseArray(uint64_t& pos, const std::string& where) {
        uint32_t defsize = readU32(pos, where, "array definition size");
        std::vector<uint8_t> def = readBlock(pos, defsize, where, "array definition");
        Cursor c(def, pos - defsize, src_.name(), where);
        c.expectTag(kArrayTag, "array tag");
        Array a;
        a.name = c.str("array name");
        std::string aw = where + " array '" + a.name + "'";
        c.setWhere(aw);
        a.hide = c.i32() != 0;
        uint64_t typeAt = c.offset();
        int32_t code = c.i32();
        if (!isKnownType(code)) c.fail("unknown type code " + std::to_string(code), typeAt);
        a.type = static_cast<DataType>(code);
        uint64_t datasize;
        if (si64_) { a.count = c.u64(); datasize = c.u64(); }
        else { a.count = c.u32(); datasize = c.u32(); }
        if (c.remaining() != 0) c.fail("array definition size does not match its fields", c.offset());
        if (a.type != DataType::Text) {
            uint64_t es = elementSize(a.type);
            if (a.count > UINT64_MAX / es || a.count * es != datasize)
                c.fail("data size " + std::to_string(datasize) + " does not match count " + std::to_string(a.count) +
                           " x " + std::to_string(es) + " bytes",
                       pos - 8);
        } else if (datasize < 4 * a.count) {
            c.fail("text data size " + std::to_string(datasize) + " is too small for " + std::to_string(a.count) +
                       " strings",
                   pos - 8);
        }
        if (datasize > src_.size() - pos)
            throw FormatError(src_.name(), aw,
                              "array data of " + std::to_string(datasize) + " bytes (count " +
                                  std::to_string(a.count) + ") is larger than the " +
                                  std::to_string(src_.size() - pos) + " bytes left in the file",
                              static_cast<int64_t>(pos));
        a.fileOffset = static_cast<int64_t>(pos);
        a.fileDataSize = datasize;
        pos += datasize;
        return a;
    }

    const ByteSource& src_;
    bool si64_;
};

File parseFile(const ByteSource& src) {
    const std::string& name = src.name();
    if (src.size() == 0) throw FormatError(name, "header", "empty file", 0);
    if (src.size() < kHeaderSize)
        throw FormatError(name, "header",
                          "file of " + std::to_string(src.size()) + " bytes is shorter than the 64-byte header", 0);
    uint8_t h[kHeaderSize];
    src.readAt(0, h, kHeaderSize);
    if (std::memcmp(h, "#FileJBD ", 9) != 0)
        throw FormatError(name, "header", "not a JBinaryData file: title does not start with '#FileJBD '", 0);
    File f;
    f.path = name;
    std::string title(reinterpret_cast<const char*>(h) + 9, 49);
    while (!title.empty() && title.back() == ' ') title.pop_back();
    f.code = title;
    uint8_t order = h[60];
    uint8_t si64 = h[61];
    if (si64 > 1) throw FormatError(name, "header", "invalid size-mode byte " + std::to_string(si64), 61);
    f.si64 = si64 == 1;
    if (f.si64) {
        if (order < 10)
            throw FormatError(name, "header", "64-bit size mode but byte order byte lacks the +10 flag", 60);
        order -= 10;
    }
    if (order == 1)
        throw FormatError(name, "header", "big-endian file: wrong byte order (only little-endian is supported)", 60);
    if (order != 0) throw FormatError(name, "header", "invalid byte order byte " + std::to_string(h[60]), 60);

    TreeParser p(src, f.si64);
    uint64_t pos = kHeaderSize;
    while (pos < src.size()) f.items.push_back(p.parseItem(pos, "", 0));
    if (f.items.empty()) throw FormatError(name, "header", "file holds a header but no item", kHeaderSize);
    return f;
}

void checkTextArray(const std::string& file, const Item& owner, const Array& a, std::span<const uint8_t> b) {
    size_t p = 0;
    for (uint64_t i = 0; i < a.count; ++i) {
        uint32_t n;
        if (p + 4 > b.size()) break;
        std::memcpy(&n, b.data() + p, 4);
        p += 4 + static_cast<size_t>(n);
        if (p > b.size()) break;
    }
    if (p != b.size())
        throw FormatError(file, "item '" + owner.path + "' array '" + a.name + "'",
                          "text array data does not hold exactly its strings", a.fileOffset);
}

void loadItem(const ByteSource& src, Item& it) {
    for (auto& a : it.arrays) {
        if (a.loaded()) continue;
        std::vector<uint8_t> b(a.fileDataSize);
        if (!b.empty()) src.readAt(static_cast<uint64_t>(a.fileOffset), b.data(), b.size());
        if (a.type == DataType::Text) checkTextArray(src.name(), it, a, b);
        a.setOwned(std::move(b));
    }
    for (auto& c : it.children) loadItem(src, c);
}

}  // namespace

std::shared_ptr<ByteSource> openFileSource(const std::string& path) { return std::make_shared<FileSource>(path); }
std::shared_ptr<ByteSource> memorySource(std::vector<uint8_t> bytes, std::string name) {
    return std::make_shared<MemorySource>(std::move(bytes), std::move(name));
}

const Item& File::root() const {
    if (items.empty()) throw FormatError(path, "", "file has no root item");
    return items.front();
}

Reader::Reader(std::shared_ptr<ByteSource> src) : src_(std::move(src)), file_(parseFile(*src_)) {}
Reader Reader::open(const std::string& path) { return Reader(openFileSource(path)); }
Reader Reader::fromMemory(std::vector<uint8_t> bytes, std::string name) {
    return Reader(memorySource(std::move(bytes), std::move(name)));
}

void Reader::readArray(const Array& a, void* dst, uint64_t dstBytes) const {
    if (a.loaded() && !a.bytes().empty()) {
        if (dstBytes != a.dataSize()) throw UsageError("readArray: destination size does not match array '" + a.name + "'");
        std::memcpy(dst, a.bytes().data(), dstBytes);
        return;
    }
    if (a.fileOffset < 0) throw UsageError("readArray: array '" + a.name + "' has no data in " + src_->name());
    if (dstBytes != a.fileDataSize)
        throw UsageError("readArray: destination of " + std::to_string(dstBytes) + " bytes for array '" + a.name +
                         "' of " + std::to_string(a.fileDataSize) + " bytes");
    if (dstBytes) src_->readAt(static_cast<uint64_t>(a.fileOffset), dst, dstBytes);
}

void Reader::readArrayBytes(const Array& a, uint64_t offset, void* dst, uint64_t bytes) const {
    const uint64_t size = a.loaded() ? a.dataSize() : a.fileDataSize;
    if (offset > size || bytes > size - offset)
        throw UsageError("readArrayBytes: bytes " + std::to_string(offset) + "+" + std::to_string(bytes) +
                         " beyond array '" + a.name + "' of " + std::to_string(size) + " bytes");
    if (bytes == 0) return;
    if (a.loaded()) return void(std::memcpy(dst, a.bytes().data() + offset, bytes));
    if (a.fileOffset < 0) throw UsageError("readArrayBytes: array '" + a.name + "' has no data in " + src_->name());
    src_->readAt(static_cast<uint64_t>(a.fileOffset) + offset, dst, bytes);
}

void Reader::loadAll() {
    for (auto& it : file_.items) loadItem(*src_, it);
}

File readFile(const std::string& path) {
    Reader r = Reader::open(path);
    r.loadAll();
    return std::move(r.file());
}

}  // namespace coast::bi4
