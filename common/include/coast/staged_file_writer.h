#pragma once
#include <cstddef>
#include <future>
#include <sys/types.h>
#include <vector>

#include "coast/atomic_file.h"

namespace coast {

// How a file's bytes go to the disk. Keep: through the page cache, which absorbs a single file (gencase's
// Case.bi4, read again by the solver) at memory speed. Bypass: with O_DIRECT, for series of large files (Part
// files, partvtk's .vtk), which buffered writes slow to the disk's write-back pace once the cache is full of them.
enum class PageCache { Keep, Bypass };

// Bytes for an AtomicFile staged in two aligned 4 MiB buffers and written in whole blocks, one buffer by a task
// while the other is filled. With PageCache::Bypass they are written with O_DIRECT (over 100 files of 90 MB,
// 1.6-4× faster than buffered on our VM, bench/RESULTS.md), or buffered where the file system refuses it; finish()
// then pads the last block and truncates the file to its length. The commit is left to the caller.
class StagedFileWriter {
public:
    static constexpr size_t kAlign = 4096;          // a multiple of every disk's logical block
    static constexpr size_t kBuffer = size_t(4) << 20;  // bytes per staging buffer

    // The buffers live in `scratch` when given (kept by a caller that writes many files), else in ones kept by
    // the calling thread between its files.
    StagedFileWriter(AtomicFile& file, PageCache cache, std::vector<char>* scratch = nullptr);
    ~StagedFileWriter();
    StagedFileWriter(const StagedFileWriter&) = delete;
    StagedFileWriter& operator=(const StagedFileWriter&) = delete;

    void put(const void* data, size_t n);
    // The free bytes of the buffer being filled (never none): fill up to `available` of them, then advance().
    char* room(size_t& available);
    void advance(size_t n) { fill_ += n; }
    void finish();

private:
    [[noreturn]] void fail() const;
    void writeAll(const char* p, size_t n);
    void swapBuffers();

    AtomicFile& file_;
    char* bufs_[2];
    int fd_;
    bool direct_ = false;
    int cur_ = 0;       // the buffer being filled
    size_t fill_ = 0;   // bytes staged in it
    off_t length_ = 0;  // bytes written to the file
    std::future<void> writing_;  // the other buffer's write
};

}  // namespace coast
