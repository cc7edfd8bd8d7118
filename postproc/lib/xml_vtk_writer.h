#pragma once
#include <memory>
#include <string>
#include <vector>

#include "coast/point_cloud.h"

namespace coast::post {

// VTK XML PolyData (.vtp) through the VTK library, binary and compressed; written atomically.
void writeVtp(const std::string& path, const PointCloud& cloud);

// What writeVtp can keep between the parts of a series (the vertex cells of one particle count).
class VtpCache {
public:
    VtpCache();
    ~VtpCache();
    VtpCache(const VtpCache&) = delete;
    VtpCache& operator=(const VtpCache&) = delete;

private:
    friend void writeVtp(const std::string&, const PointCloud&, VtpCache&);
    struct Verts;
    std::unique_ptr<Verts> verts_;
};
// The same file; the arrays are handed to VTK without copies and the file written straight to disk.
void writeVtp(const std::string& path, const PointCloud& cloud, VtpCache& cache);

// One dataset of a ParaView time series.
struct PvdEntry {
    double time = 0;
    std::string file;  // relative to the .pvd
};
// A .pvd collection so ParaView animates the series with the real times; written atomically.
void writePvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace coast::post
