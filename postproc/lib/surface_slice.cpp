#include "surface_slice.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "coast/error.h"
#include "tool_options.h"

namespace coast::post {

namespace {

using V = std::array<double, 3>;
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// New arrays like the surface's point arrays (Normals left out: a cut's tangent has none), empty.
std::vector<std::pair<vtkDataArray*, vtkSmartPointer<vtkDataArray>>> likeArrays(vtkPolyData* s, SliceData data) {
    std::vector<std::pair<vtkDataArray*, vtkSmartPointer<vtkDataArray>>> out;
    if (data == SliceData::None) return out;
    vtkPointData* pd = s->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkDataArray* src = pd->GetArray(a);
        if (!src || !src->GetName() || std::strcmp(src->GetName(), "Normals") == 0) continue;
        vtkSmartPointer<vtkDataArray> dst;
        dst.TakeReference(src->NewInstance());
        dst->SetName(src->GetName());
        dst->SetNumberOfComponents(src->GetNumberOfComponents());
        out.emplace_back(src, dst);
    }
    return out;
}

// Integer arrays (Idp, Type, Mk) name a particle or its kind: cut points take the nearer vertex's, never a blend.
bool isLabel(vtkDataArray* a) { return a->GetDataType() != VTK_FLOAT && a->GetDataType() != VTK_DOUBLE; }

vtkSmartPointer<vtkIntArray> sliceArray() {
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName("Slice");
    return a;
}

}  // namespace

std::vector<SlicePlane> slicePlanes(const ToolOptions& opt) {
    std::vector<SlicePlane> planes;
    for (const auto& [name, value] : opt.ordered()) {
        SlicePlane p;
        if (name == "slicevec") {
            auto v = parseNumbers(value, 6, "-slicevec");
            p = {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
            if (!(dot(p.normal, p.normal) > 0)) throw UsageError("-slicevec: the normal must not be zero");
        } else if (name == "slice3pt") {
            auto v = parseNumbers(value, 9, "-slice3pt");
            const V a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]}, c{v[6], v[7], v[8]};
            p = {a, cross(sub(b, a), sub(c, a))};
            if (!(dot(p.normal, p.normal) > 0)) throw UsageError("-slice3pt: the three points lie on one line");
        } else {
            continue;
        }
        planes.push_back(p);
    }
    return planes;
}

SliceData parseSliceData(const std::string& mode) {
    if (mode == "none") return SliceData::None;
    if (mode == "nearest") return SliceData::Nearest;
    if (mode == "interpolate") return SliceData::Interpolate;
    throw UsageError("-slicedata: expected none, nearest or interpolate, not '" + mode + "'");
}

vtkSmartPointer<vtkPolyData> sliceSurface(vtkPolyData* s, const std::vector<SlicePlane>& planes, SliceData data) {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToFloat();
    vtkNew<vtkCellArray> lines;
    auto arrays = likeArrays(s, data);
    auto slice = sliceArray();
    const vtkIdType n = s->GetNumberOfPoints();
    std::vector<double> d(static_cast<size_t>(n));
    std::unordered_map<uint64_t, vtkIdType> onEdge;  // cut point of edge (a, b), a < b
    vtkNew<vtkIdList> cell;
    for (size_t pi = 0; pi < planes.size(); ++pi) {
        const V& o = planes[pi].point;
        V nrm = planes[pi].normal;
        const double len = std::sqrt(dot(nrm, nrm));
        for (double& c : nrm) c /= len;
        for (vtkIdType i = 0; i < n; ++i) {
            double q[3];
            s->GetPoint(i, q);
            d[size_t(i)] = dot(nrm, sub({q[0], q[1], q[2]}, o));
        }
        onEdge.clear();
        // The cut point of one edge, made once for both triangles that share it.
        auto cutPoint = [&](vtkIdType a, vtkIdType b) {
            if (a > b) std::swap(a, b);
            const uint64_t key = uint64_t(a) * uint64_t(n) + uint64_t(b);
            if (auto it = onEdge.find(key); it != onEdge.end()) return it->second;
            const double t = d[size_t(a)] / (d[size_t(a)] - d[size_t(b)]);
            double pa[3], pb[3];
            s->GetPoint(a, pa);
            s->GetPoint(b, pb);
            const vtkIdType id = pts->InsertNextPoint(pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]),
                                                      pa[2] + t * (pb[2] - pa[2]));
            for (auto& [src, dst] : arrays) {
                if (data == SliceData::Nearest || isLabel(src)) {  // a particle's Idp, Type, Mk: never blended
                    dst->InsertNextTuple(t < 0.5 ? a : b, src);
                    continue;
                }
                double v[9];  // the surface's arrays have at most 3 components
                const int nc = std::min(src->GetNumberOfComponents(), 9);
                for (int c = 0; c < nc; ++c) v[c] = (1 - t) * src->GetComponent(a, c) + t * src->GetComponent(b, c);
                dst->InsertNextTuple(v);
            }
            onEdge.emplace(key, id);
            return id;
        };
        vtkCellArray* polys = s->GetPolys();
        polys->InitTraversal();
        while (polys->GetNextCell(cell)) {
            const vtkIdType m = cell->GetNumberOfIds();
            vtkIdType ends[2];
            int found = 0;
            for (vtkIdType k = 0; k < m && found < 2; ++k) {
                const vtkIdType a = cell->GetId(k), b = cell->GetId((k + 1) % m);
                // A vertex on the plane counts as above it, so a crossing is never found twice.
                if ((d[size_t(a)] >= 0) != (d[size_t(b)] >= 0)) ends[found++] = cutPoint(a, b);
            }
            if (found < 2 || ends[0] == ends[1]) continue;
            lines->InsertNextCell(2, ends);
            slice->InsertNextValue(int(pi) + 1);
        }
    }
    out->SetPoints(pts);
    out->SetLines(lines);
    for (auto& [src, dst] : arrays) out->GetPointData()->AddArray(dst);
    out->GetCellData()->AddArray(slice);
    return out;
}

vtkSmartPointer<vtkPolyData> sliceOf2DLine(vtkPolyData* line, SliceData data) {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(line->GetPoints());
    out->SetLines(line->GetLines());
    for (auto& [src, dst] : likeArrays(line, data)) out->GetPointData()->AddArray(src);
    auto slice = sliceArray();
    for (vtkIdType c = 0; c < out->GetNumberOfLines(); ++c) slice->InsertNextValue(1);
    out->GetCellData()->AddArray(slice);
    return out;
}

}  // namespace coast::post
