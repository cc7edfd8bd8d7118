// isosurface -saveslice on boxes of still water whose surface is known: the particles' volume ends dp/2 beyond
// the outer particle centres, so every cut of the surface must lie on those faces.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>

#include <cmath>
#include <map>
#include <set>

#include "isosurface_tool.h"
#include "synthetic_data.h"
#include "test_support.h"
#include "tool_run.h"

using namespace coast;
using namespace coast::post;
namespace fs = std::filesystem;

namespace {

constexpr double kDp = 0.02, kLo = 0.09, kHi = 0.31;  // lattice 0.1..0.3: faces half a dp outside

vtkSmartPointer<vtkPolyData> readVtk(const fs::path& f) {
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(f.string().c_str());
    r->Update();
    vtkSmartPointer<vtkPolyData> p = r->GetOutput();
    return p;
}

fs::path cubeOfWater(const std::string& name, bool twoD) {
    fs::path d = test::scratchDir(name);
    test::SyntheticParticles p;
    test::addLattice(p, kDp, 0.1, 0.3, 0.1, twoD ? 0.1 : 0.3, 0.1, 0.3,
                     [](double, double, double) { return std::array<float, 3>{1, 2, 3}; });
    test::writeSyntheticPart(d / "data", 0, 0.25, kDp, twoD, p);
    return d;
}

// The points of one plane's segments (cell data Slice = plane) and how many segments use each.
std::map<vtkIdType, int> pointsOfPlane(vtkPolyData* s, int plane) {
    std::map<vtkIdType, int> uses;
    auto* slice = s->GetCellData()->GetArray("Slice");
    EXPECT_NE(slice, nullptr);
    if (!slice) return uses;
    for (vtkIdType c = 0; c < s->GetNumberOfCells(); ++c) {
        if (slice->GetComponent(c, 0) != plane) continue;
        vtkCell* cell = s->GetCell(c);
        EXPECT_EQ(cell->GetNumberOfPoints(), 2);
        for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k) ++uses[cell->GetPointId(k)];
    }
    return uses;
}

// In the plane's own two coordinates (a, b): on the square outline of the water's faces. Away from the
// corners (which the kernel sum rounds) a point lies within dp/4 of a face; anywhere it is outside the
// square shrunk by a dp and inside the square grown by dp/4.
void expectOnSquare(double a, double b) {
    auto nearFace = [](double x) { return std::min(std::abs(x - kLo), std::abs(x - kHi)) < kDp / 4; };
    const double ca = std::abs(a - 0.2), cb = std::abs(b - 0.2);
    EXPECT_LT(std::max(ca, cb), 0.11 + kDp / 4) << a << " " << b;
    EXPECT_GT(std::max(ca, cb), 0.11 - kDp) << a << " " << b;
    if (cb < 0.07) {
        EXPECT_TRUE(nearFace(a)) << a << " " << b;
    }
    if (ca < 0.07) {
        EXPECT_TRUE(nearFace(b)) << a << " " << b;
    }
}

}  // namespace

TEST(IsoSurfaceSlice, CutsOfACubeOfWaterLieOnItsFaces) {
    const fs::path d = cubeOfWater("slice_cube", false);
    // A horizontal plane at mid-depth and a vertical one x = 0.2 given by three points.
    ASSERT_EQ(runIsoSurface({"-dirin", (d / "data").string(), "-saveiso", (d / "Surface").string(), "-vars:-all,+vel",
                             "-saveslice", (d / "Slices").string(), "-slicevec:0.2:0.2:0.2:0:0:1",
                             "-slice3pt:0.2:0:0:0.2:1:0:0.2:0:1", "-quiet"}),
              0);
    auto s = readVtk(d / "Slices_0000.vtk");
    auto* vel = s->GetPointData()->GetArray("Vel");
    ASSERT_NE(vel, nullptr);
    for (int plane : {1, 2}) {
        SCOPED_TRACE(plane);
        auto uses = pointsOfPlane(s, plane);
        ASSERT_GT(uses.size(), 60u);  // an outline of 0.88 m cut from a grid of dp/2
        double length = 0;
        for (const auto& [id, n] : uses) {
            EXPECT_EQ(n, 2) << "a closed surface cuts into closed lines";
            double q[3];
            s->GetPoint(id, q);
            if (plane == 1) {
                EXPECT_NEAR(q[2], 0.2, 1e-6);
                expectOnSquare(q[0], q[1]);
            } else {
                EXPECT_NEAR(q[0], 0.2, 1e-6);
                expectOnSquare(q[1], q[2]);
            }
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(vel->GetComponent(id, k), k + 1.0, 1e-5);  // v = (1, 2, 3)
        }
        auto* slice = s->GetCellData()->GetArray("Slice");
        for (vtkIdType c = 0; c < s->GetNumberOfCells(); ++c) {
            if (slice->GetComponent(c, 0) != plane) continue;
            double a[3], b[3];
            s->GetPoint(s->GetCell(c)->GetPointId(0), a);
            s->GetPoint(s->GetCell(c)->GetPointId(1), b);
            length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        }
        // The square's perimeter 4 × 0.22 m, less what the rounded corners cut off (at most 2 dp each).
        EXPECT_LT(length, 0.88 + 1e-3);
        EXPECT_GT(length, 0.88 - 4 * 2 * kDp * (2 - M_PI / 2));
    }
    // The vertical cut reaches the free surface: its highest point is the top face.
    double b[6];
    s->GetBounds(b);
    EXPECT_NEAR(b[5], kHi, kDp / 4);
    // -vars:-all,+vel: the surface carries Vel only.
    auto surface = readVtk(d / "Surface_0000.vtk");
    EXPECT_NE(surface->GetPointData()->GetArray("Vel"), nullptr);
    EXPECT_EQ(surface->GetPointData()->GetArray("Rhop"), nullptr);
    EXPECT_EQ(surface->GetPointData()->GetArray("Press"), nullptr);
    EXPECT_TRUE(fs::exists(d / "Slices.pvd"));
}

TEST(IsoSurfaceSlice, SliceDataNoneAndNearest) {
    const fs::path d = cubeOfWater("slice_data", false);
    for (const char* mode : {"none", "nearest"}) {
        SCOPED_TRACE(mode);
        const fs::path stem = d / mode / "Slices";
        ASSERT_EQ(runIsoSurface({"-dirin", (d / "data").string(), "-saveslice", stem.string(),
                                 "-slicevec:0.2:0.2:0.2:0:0:1", std::string("-slicedata:") + mode, "-savexml:0", "-quiet"}),
                  0);
        auto s = readVtk(d / mode / "Slices_0000.vtk");
        ASSERT_GT(s->GetNumberOfLines(), 60);
        auto* vel = s->GetPointData()->GetArray("Vel");
        auto* rhop = s->GetPointData()->GetArray("Rhop");
        if (std::string(mode) == "none") {
            EXPECT_EQ(vel, nullptr);
            EXPECT_EQ(rhop, nullptr);
        } else {
            ASSERT_NE(rhop, nullptr);
            for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i) EXPECT_NEAR(rhop->GetComponent(i, 0), 1000, 1e-3);
        }
        EXPECT_FALSE(fs::exists(d / mode / "Slices.pvd"));
    }
}

TEST(IsoSurfaceSlice, TwoDSliceIsTheSurfaceLine) {
    // As IsoSurface in 2-D: no plane given, the slice is the free-surface line of the square of water.
    const fs::path d = cubeOfWater("slice_2d", true);
    ASSERT_EQ(runIsoSurface({"-dirin", (d / "data").string(), "-saveslice", (d / "surface" / "Slices").string(), "-quiet"}),
              0);
    EXPECT_FALSE(fs::exists(d / "surface" / "Slices_Slice_0000.vtk"));
    auto s = readVtk(d / "surface" / "Slices_0000.vtk");
    auto uses = pointsOfPlane(s, 1);
    ASSERT_GT(uses.size(), 60u);
    for (const auto& [id, n] : uses) {
        double q[3];
        s->GetPoint(id, q);
        EXPECT_NEAR(q[1], 0.1, 1e-6);  // the 2-D plane y
        expectOnSquare(q[0], q[2]);
    }
    EXPECT_NE(s->GetPointData()->GetArray("Vel"), nullptr);
}

TEST(IsoSurfaceSlice, BadSliceOptionsAreRefusedByName) {
    const fs::path d3 = cubeOfWater("slice_bad3", false), d2 = cubeOfWater("slice_bad2", true);
    const std::string data3 = (d3 / "data").string(), data2 = (d2 / "data").string(), out = (d3 / "o" / "S").string();
    auto run = test::refusalRunner(runIsoSurface);
    EXPECT_EQ(run({"-dirin", data3, "-saveslice", out}, "-saveslice needs -slicevec or -slice3pt"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveslice", out, "-slicevec:0:0:0:0:0:0"}, "normal must not be zero"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveslice", out, "-slice3pt:0:0:0:1:1:1:2:2:2"}, "on one line"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveslice", out, "-slicevec:0:0:0:0:0"}, "-slicevec: expected 6 numbers"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveslice", out, "-slicevec:0:0:0:0:0:1", "-slicedata:linear"}, "-slicedata"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveiso", out, "-slicevec:0:0:0:0:0:1"}, "define the planes"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveiso", out, "-slicedata:none"}, "-slicedata is for -saveslice"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveiso", out, "-vars:-all,vel,ace"}, "ace is not supported"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveiso", out, "-kclimit:0.5"}, "-kclimit is not supported"), 2);
    EXPECT_EQ(run({"-dirin", data3, "-saveiso", out, "-isovar:mass:3"}, "-isovar is not supported"), 2);
    EXPECT_EQ(run({"-dirin", data3}, "nothing to do"), 2);
    EXPECT_EQ(run({"-dirin", data2, "-saveslice", out, "-slicevec:0:0:0:1:0:0"}, "in 2-D the slice"), 2);
    EXPECT_FALSE(fs::exists(d3 / "o"));
}

// -vars as DualSPHysics's dam-break script gives it (-vars:-all,vel,rhop,idp,type) and the other particle
// variables: labels are the nearest particle's (checked here by brute force over the lattice), mass and volume
// are interpolated (ρ0·dp³ and dp³ for still water at ρ0), and a slice never blends two particles' Idp.
TEST(IsoSurfaceSlice, ParticleVariablesOnTheSurface) {
    fs::path d = test::scratchDir("surface_vars");
    test::SyntheticParticles p;
    test::addLattice(p, kDp, 0.1, 0.3, 0.1, 0.3, 0.1, 0.3);
    for (size_t k = 0; k < p.size(); ++k) p.ids.push_back(uint32_t(100 + 3 * k));  // ids are not indices
    test::writeSyntheticPart(d / "data", 0, 0.25, kDp, false, p);
    ASSERT_EQ(runIsoSurface({"-dirin", (d / "data").string(), "-saveiso", (d / "Surface").string(), "-saveslice",
                             (d / "Slices").string(), "-slicevec:0.2:0.2:0.2:0:0:1",
                             "-vars:-all,vel,rhop,idp,type,mk,mass,vol", "-savexml:0", "-quiet"}),
              0);
    auto s = readVtk(d / "Surface_0000.vtk");
    ASSERT_GT(s->GetNumberOfPoints(), 500);
    auto* idp = s->GetPointData()->GetArray("Idp");
    auto* type = s->GetPointData()->GetArray("Type");
    auto* mk = s->GetPointData()->GetArray("Mk");
    auto* mass = s->GetPointData()->GetArray("Mass");
    auto* vol = s->GetPointData()->GetArray("Vol");
    ASSERT_TRUE(idp && type && mk && mass && vol);
    EXPECT_NE(s->GetPointData()->GetArray("Vel"), nullptr);
    EXPECT_EQ(s->GetPointData()->GetArray("Press"), nullptr);  // -all,vel,rhop,... leaves press out
    std::set<double> surfaceIds;
    for (vtkIdType i = 0; i < s->GetNumberOfPoints(); i += 7) {
        double q[3];
        s->GetPoint(i, q);
        size_t best = 0;
        double bestD = 1e300;
        for (size_t k = 0; k < p.size(); ++k) {
            const double dx = p.pos[3 * k] - q[0], dy = p.pos[3 * k + 1] - q[1], dz = p.pos[3 * k + 2] - q[2];
            const double dd = dx * dx + dy * dy + dz * dz;
            if (dd < bestD - 1e-12) bestD = dd, best = k;
        }
        EXPECT_EQ(idp->GetComponent(i, 0), p.ids[best]) << q[0] << " " << q[1] << " " << q[2];
        EXPECT_EQ(type->GetComponent(i, 0), 3);  // fluid
        EXPECT_EQ(mk->GetComponent(i, 0), 1);    // the synthetic head's fluid block
        EXPECT_NEAR(mass->GetComponent(i, 0), 1000 * kDp * kDp * kDp, 1e-9);
        EXPECT_NEAR(vol->GetComponent(i, 0), kDp * kDp * kDp, 1e-12);
    }
    for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i) surfaceIds.insert(idp->GetComponent(i, 0));
    auto cut = readVtk(d / "Slices_0000.vtk");
    ASSERT_GT(cut->GetNumberOfLines(), 60);
    auto* cutIdp = cut->GetPointData()->GetArray("Idp");
    ASSERT_NE(cutIdp, nullptr);
    for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); ++i) EXPECT_EQ(surfaceIds.count(cutIdp->GetComponent(i, 0)), 1u);
}
