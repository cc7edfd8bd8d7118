#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coast/bi4_item.h"
#include "coast/staged_file_writer.h"

namespace coast::bi4 {

// Where bytes come from: a file (pread, nothing mapped) or memory (tests, fuzzing).
class ByteSource {
public:
    virtual ~ByteSource() = default;
    virtual uint64_t size() const = 0;
    virtual void readAt(uint64_t offset, void* dst, size_t n) const = 0;  // caller has checked bounds
    virtual const std::string& name() const = 0;
};
std::shared_ptr<ByteSource> openFileSource(const std::string& path);
std::shared_ptr<ByteSource> memorySource(std::vector<uint8_t> bytes, std::string name = "<memory>");

// A whole container: the header and its top-level items (one for an ordinary file, several for an
// appended "list" file such as PartInfo.ibi4).
struct File {
    std::string code;        // file code from the title ("JPartDataBi4", "JPartDataBi4_Info", …)
    bool si64 = false;       // 64-bit array counts and sizes
    std::vector<Item> items;
    std::string path;

    const Item& root() const;
};

inline constexpr size_t kHeaderSize = 64;
inline constexpr uint64_t kSi64Threshold = 4228102018ull;  // spec §1.8

// Reads the item tree of a container without loading array data; arrays are then read on demand,
// straight into caller memory.
class Reader {
public:
    static Reader open(const std::string& path);
    static Reader fromMemory(std::vector<uint8_t> bytes, std::string name = "<memory>");
    explicit Reader(std::shared_ptr<ByteSource> src);

    const File& file() const { return file_; }
    File& file() { return file_; }
    const std::string& path() const { return src_->name(); }

    // Reads the array's data into dst, which must hold exactly a.dataSize() bytes.
    void readArray(const Array& a, void* dst, uint64_t dstBytes) const;
    // Reads `bytes` bytes of the array's data from byte `offset` of it (a slice of its elements).
    void readArrayBytes(const Array& a, uint64_t offset, void* dst, uint64_t bytes) const;
    template <class T> std::vector<T> readArray(const Array& a) const {
        std::vector<T> v(a.dataSize() / sizeof(T));
        readArray(a, v.data(), v.size() * sizeof(T));
        return v;
    }
    // Loads every array into memory (for rewriting or for small files).
    void loadAll();

private:
    std::shared_ptr<ByteSource> src_;
    File file_;
};

// Reads a whole file with every array loaded.
File readFile(const std::string& path);

// Serialized size of an item (and children) in the given size mode.
uint64_t itemSize(const Item& it, bool si64);

enum class SizeMode { Auto, Bits32, Bits64 };

// Writes a container atomically (temporary file then rename). Every array must be loaded.
void writeFile(const File& f, const std::string& path, SizeMode mode = SizeMode::Auto,
               PageCache cache = PageCache::Keep);
std::vector<uint8_t> serialize(const File& f, SizeMode mode = SizeMode::Auto);

// Appends top-level items to an appended file, creating it with `code` when absent; atomic.
void appendItems(const std::string& path, const std::string& code, const std::vector<const Item*>& items);

}  // namespace coast::bi4
