#include "surface_particle_vars.h"

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>
#include <cstdint>

namespace coast::post {

namespace {

bool wants(const std::vector<std::string>& vars, const char* v) { return std::find(vars.begin(), vars.end(), v) != vars.end(); }

}  // namespace

void addSurfaceParticleVars(vtkPolyData* mesh, const std::vector<std::string>& vars, const PointInterpolator& interp,
                            const PartSnapshot& snap, const std::vector<float>& mass, const CaseBlocks& blocks) {
    const bool idp = wants(vars, "idp"), type = wants(vars, "type"), mk = wants(vars, "mk");
    const bool massVar = wants(vars, "mass"), vol = wants(vars, "vol");
    const vtkIdType n = mesh->GetNumberOfPoints();
    vtkNew<vtkUnsignedIntArray> aIdp;
    vtkNew<vtkUnsignedCharArray> aType;
    vtkNew<vtkUnsignedShortArray> aMk;
    vtkNew<vtkFloatArray> aMass, aVol;
    aIdp->SetName("Idp"), aType->SetName("Type"), aMk->SetName("Mk"), aMass->SetName("Mass"), aVol->SetName("Vol");
    if (idp) aIdp->SetNumberOfTuples(n);
    if (type) aType->SetNumberOfTuples(n);
    if (mk) aMk->SetNumberOfTuples(n);
    if (massVar) aMass->SetNumberOfTuples(n);
    if (vol) aVol->SetNumberOfTuples(n);
    if (idp || type || mk) {
        // Labels by the nearest particle: found once per vertex, then looked up (the lookup is not thread-safe).
        std::vector<int64_t> near(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 256)
        for (vtkIdType i = 0; i < n; ++i) {
            double p[3];
            mesh->GetPoint(i, p);
            near[size_t(i)] = interp.nearest({p[0], p[1], p[2]});
        }
        BlockLookup lookup(blocks);
        for (vtkIdType i = 0; i < n; ++i) {
            const int64_t j = near[size_t(i)];
            const uint32_t id = j < 0 ? UINT32_MAX : snap.idp[size_t(j)];
            if (idp) aIdp->SetValue(i, id);
            if (type) aType->SetValue(i, j < 0 ? 255 : static_cast<unsigned char>(lookup.typeOf(id)));
            if (mk) aMk->SetValue(i, j < 0 ? 65535 : static_cast<unsigned short>(lookup.mkOf(id)));
        }
    }
    if (massVar || vol) {
#pragma omp parallel for schedule(dynamic, 256)
        for (vtkIdType i = 0; i < n; ++i) {
            double p[3];
            mesh->GetPoint(i, p);
            const std::array<double, 3> q{p[0], p[1], p[2]};
            if (massVar) aMass->SetValue(i, static_cast<float>(interp.shepardOf(q, [&](uint32_t j) { return double(mass[j]); })));
            if (vol)
                aVol->SetValue(i, static_cast<float>(interp.shepardOf(q, [&](uint32_t j) { return double(mass[j]) / snap.rhop[j]; })));
        }
    }
    vtkPointData* pd = mesh->GetPointData();
    if (idp) pd->AddArray(aIdp);
    if (type) pd->AddArray(aType);
    if (mk) pd->AddArray(aMk);
    if (massVar) pd->AddArray(aMass);
    if (vol) pd->AddArray(aVol);
}

}  // namespace coast::post
