#include "coast/staged_file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include "coast/error.h"

namespace coast {

StagedFileWriter::StagedFileWriter(AtomicFile& file, PageCache cache, std::vector<char>* scratch)
    : file_(file), fd_(::fileno(file.stream())) {
    thread_local std::vector<char> own;  // 8 MiB per writing thread, touched once rather than per file
    std::vector<char>& mem = scratch ? *scratch : own;
    if (mem.size() < 2 * kBuffer + kAlign) mem.resize(2 * kBuffer + kAlign);
    const auto at = reinterpret_cast<uintptr_t>(mem.data());
    bufs_[0] = mem.data() + (kAlign - at % kAlign) % kAlign;
    bufs_[1] = bufs_[0] + kBuffer;
    const int flags = cache == PageCache::Bypass ? ::fcntl(fd_, F_GETFL) : -1;
    direct_ = flags >= 0 && ::fcntl(fd_, F_SETFL, flags | O_DIRECT) == 0;
}

StagedFileWriter::~StagedFileWriter() {
    if (writing_.valid()) writing_.wait();  // a failed write: the buffers outlive the task
}

void StagedFileWriter::fail() const {
    throw FormatError(file_.path(), "", std::string("write failed: ") + std::strerror(errno));
}

void StagedFileWriter::writeAll(const char* p, size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd_, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0 && errno == EINVAL && direct_) {  // accepted by fcntl, refused by the file system
            direct_ = false;
            if (::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_DIRECT) != 0) fail();
            continue;
        }
        if (w <= 0) fail();
        p += w;
        n -= static_cast<size_t>(w);
        length_ += w;
    }
}

// Hands the full buffer to a write task once the other one's write is done, and fills the other.
void StagedFileWriter::swapBuffers() {
    if (writing_.valid()) writing_.get();
    writing_ = std::async(std::launch::async, [this, p = bufs_[cur_]] { writeAll(p, kBuffer); });
    cur_ ^= 1;
    fill_ = 0;
}

char* StagedFileWriter::room(size_t& available) {
    if (fill_ == kBuffer) swapBuffers();
    available = kBuffer - fill_;
    return bufs_[cur_] + fill_;
}

void StagedFileWriter::put(const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        size_t available;
        char* out = room(available);
        const size_t m = n < available ? n : available;
        std::memcpy(out, p, m);
        advance(m);
        p += m;
        n -= m;
    }
}

void StagedFileWriter::finish() {
    if (writing_.valid()) writing_.get();
    const off_t end = length_ + static_cast<off_t>(fill_);
    if (direct_) {
        const size_t padded = (fill_ + kAlign - 1) / kAlign * kAlign;
        std::memset(bufs_[cur_] + fill_, 0, padded - fill_);
        fill_ = padded;
    }
    writeAll(bufs_[cur_], fill_);
    fill_ = 0;
    if (length_ != end && ::ftruncate(fd_, end) != 0) fail();
}

}  // namespace coast
