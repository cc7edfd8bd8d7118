#pragma once
#include <optional>
#include <string>
#include <vector>

#include "free_particles.h"
#include "point_label.h"
#include "shape_collector.h"
#include "transform.h"

namespace coast::gencase {

enum class DrawMode { Full, Solid, Face, Wire };

// What <setdrawmode>, <setmk…>, <setshapemode> and the transform commands have set so far.
struct DrawState {
    DrawMode mode = DrawMode::Solid;    // GenCase's default
    std::optional<PointLabel> label;    // none until a setmk… command: shapes then give nothing
    Transform matrix;
    std::vector<Transform> saved;
    uint32_t mkFluidFirst = 1, mkBoundFirst = 1;
    uint32_t boundCount = kMaxMkType + 1, fluidCount = kMaxMkType + 1;  // from <mkconfig>
    // <setshapemode>: which shapes are recorded, and in which of the two files (dp-snapped, actual).
    bool shapeBound = true, shapeFluid = true, shapeVoid = false, shapeDp = false, shapeReal = true;
    ShapeCollector shapesDp, shapesReal;
    bool boxLimitFull = false;  // <setboxlimitmode mode="full">: a fillbox includes its own limit faces
    std::vector<ShapeFile> shapeFiles;
    std::vector<unsigned> shapeMks, shapeMkbounds;  // of the collected shapes, in drawing order
    // <setactive drawpoints drawshapes>: shapes may be drawn for their outline only (mDBC geometry).
    bool drawPoints = true, drawShapes = true;
    bool normalInvert = false;  // <setnormalinvert>: recorded polygons turned to face inwards
    // <setfrdrawmode auto="true">: shapes give particles off the lattice (2-D cylinders and lines so far).
    bool freeDraw = false;
    std::vector<FreeParticle> freeParticles;

    // Global mk of the current label (for VTK shapes); -1 for void.
    int currentMk() const {
        if (!label || isVoid(*label)) return -1;
        return static_cast<int>(mkTypeOf(*label) + (isFluid(*label) ? mkFluidFirst : mkBoundFirst));
    }
    bool recordsShapes() const {
        if (!drawShapes) return false;
        if (!label || isVoid(*label)) return false;  // void shapes: GenCase's file content for them is unknown
        return isFluid(*label) ? shapeFluid : shapeBound;
    }
    // Calls f(collector, dp) for each file being recorded: the dp one first, as GenCase writes them.
    template <class F> void forEachShapeFile(F&& f) {
        if (shapeDp) f(shapesDp, true);
        if (shapeReal) f(shapesReal, false);
    }
};

}  // namespace coast::gencase
