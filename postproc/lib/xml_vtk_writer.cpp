#include "xml_vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedShortArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "coast/atomic_file.h"
#include "coast/error.h"

namespace coast::post {

namespace {

// The cloud's own memory handed to VTK without a copy (save = 1: VTK never frees it); the writer only reads it.
template <class VtkArray, class T> vtkSmartPointer<vtkDataArray> wrapArray(const PointField& f, const std::vector<T>& v) {
    auto a = vtkSmartPointer<VtkArray>::New();
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetArray(const_cast<T*>(v.data()), static_cast<vtkIdType>(v.size()), 1);
    return a;
}

vtkSmartPointer<vtkDataArray> toVtk(const PointField& f) {
    switch (f.data.index()) {
        case 0: return wrapArray<vtkFloatArray>(f, std::get<0>(f.data));
        case 1: return wrapArray<vtkUnsignedIntArray>(f, std::get<1>(f.data));
        case 2: return wrapArray<vtkIntArray>(f, std::get<2>(f.data));
        case 3: return wrapArray<vtkUnsignedShortArray>(f, std::get<3>(f.data));
        default: return wrapArray<vtkUnsignedCharArray>(f, std::get<4>(f.data));
    }
}

// A temporary file beside `path`, renamed into place by commit() and removed otherwise, for writers
// (VTK's) that open the file by name themselves.
class TempName {
public:
    explicit TempName(const std::string& path) : path_(path) {
        std::filesystem::path p(path);
        std::string dir = p.has_parent_path() ? p.parent_path().string() : std::string(".");
        std::string pattern = dir + "/." + p.filename().string() + ".tmpXXXXXX";
        std::vector<char> buf(pattern.begin(), pattern.end());
        buf.push_back('\0');
        int fd = ::mkstemp(buf.data());
        if (fd < 0) throw FormatError(path, "", std::string("cannot create a file in '") + dir + "': " + std::strerror(errno));
        ::close(fd);
        tmp_ = buf.data();
    }
    ~TempName() {
        if (!tmp_.empty()) ::unlink(tmp_.c_str());
    }
    TempName(const TempName&) = delete;
    TempName& operator=(const TempName&) = delete;
    const std::string& tmp() const { return tmp_; }
    void commit() {
        ::chmod(tmp_.c_str(), 0644);
        if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
            throw FormatError(path_, "", std::string("cannot write file: ") + std::strerror(errno));
        tmp_.clear();
    }

private:
    std::string path_, tmp_;
};

}  // namespace

struct VtpCache::Verts {
    // For one particle count: the polydata with its vertex cells (VTK's writer asks for every cell's
    // type, which builds a map of the cells once per polydata: kept, it is not rebuilt for every part).
    vtkSmartPointer<vtkPolyData> poly;
    vtkIdType np = -1;
};

VtpCache::VtpCache() : verts_(std::make_unique<Verts>()) {}
VtpCache::~VtpCache() = default;

void writeVtp(const std::string& path, const PointCloud& c) {
    VtpCache cache;
    writeVtp(path, c, cache);
}

void writeVtp(const std::string& path, const PointCloud& c, VtpCache& cache) {
    const vtkIdType np = static_cast<vtkIdType>(c.size());
    vtkNew<vtkFloatArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetArray(const_cast<float*>(c.pos.data()), static_cast<vtkIdType>(c.pos.size()), 1);
    vtkNew<vtkPoints> pts;
    pts->SetData(xyz);
    // One vertex per point (offsets 0..np, connectivity 0..np-1), built once per particle count.
    if (cache.verts_->np != np || !cache.verts_->poly) {
        vtkNew<vtkIdTypeArray> offsets, conn;
        offsets->SetNumberOfValues(np + 1);
        conn->SetNumberOfValues(np);
        vtkIdType* o = offsets->GetPointer(0);
        vtkIdType* k = conn->GetPointer(0);
        for (vtkIdType i = 0; i < np; ++i) o[i] = k[i] = i;
        o[np] = np;
        vtkNew<vtkCellArray> cells;
        cells->SetData(offsets, conn);
        cache.verts_->poly = vtkSmartPointer<vtkPolyData>::New();
        cache.verts_->poly->SetVerts(cells);
        cache.verts_->np = np;
    }
    vtkPolyData* poly = cache.verts_->poly;
    poly->SetPoints(pts);
    poly->GetPointData()->Initialize();  // the previous part's arrays out
    for (const auto& f : c.fields) poly->GetPointData()->AddArray(toVtk(f));
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();  // raw appended bytes: smaller and faster than base64
    w->SetCompressorTypeToLZ4();  // zlib costs ~4x the whole legacy write; LZ4 keeps .vtp cheap
    // Straight to a file: an output string grows by reallocation, copying the whole file several times.
    TempName tmp(path);
    w->SetFileName(tmp.tmp().c_str());
    const bool ok = w->Write();
    poly->SetPoints(nullptr);  // the cloud's memory is not VTK's to keep
    poly->GetPointData()->Initialize();
    if (!ok) throw FormatError(path, "", "VTK could not write the PolyData");
    tmp.commit();
}

void writePvd(const std::string& path, const std::vector<PvdEntry>& entries) {
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
    char t[64];
    for (const auto& e : entries) {
        std::snprintf(t, sizeof t, "%.9g", e.time);
        o << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
    }
    o << "  </Collection>\n</VTKFile>\n";
    writeFileAtomic(path, o.str());
}

}  // namespace coast::post
