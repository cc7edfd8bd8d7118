#pragma once
#include <string>
#include <vector>

#include "../physics/vec3.h"
#include "coast/case_xml.h"

namespace coast::sph {

class Backend;

// <special><gauges>: velocity and water-level (swl) gauges computed during the run at their own interval and
// written as DualSPHysics writes them (GaugesVel_<name>.csv, GaugesSWL_<name>.csv in the output folder).
// maxz gauges (GaugesMaxZ_<name>.csv) too; force and mesh gauges are refused with their line.
class GaugeSet {
public:
    GaugeSet() = default;
    // twoD: the default mass limit (0.4 in 2-D, 0.5 in 3-D); dp and massFluid: coefdp and a masslimit value.
    GaugeSet(const CaseXml& xml, bool twoD, double dp, double massFluid);
    bool empty() const { return gauges_.empty(); }
    // The intervals left open in the XML: compute and output every TimeOut (the run's own), over the whole run.
    void resolveTimes(double timeOut);
    // At time t (after a step, or the run's start): computes the gauges that are due and keeps the rows due.
    void update(double t, Backend& backend);
    // Writes each gauge with output on (the whole file, atomically); returns the files written.
    std::vector<std::string> save(const std::string& outDir) const;
    std::vector<std::string> describe() const;

    struct Gauge {
        enum class Kind { Velocity, Swl, MaxZ } kind = Kind::Velocity;
        std::string name;
        Vec3d point{0, 0, 0};              // velocity
        Vec3d p0{0, 0, 0}, p2{0, 0, 0};     // swl: a vertical line from p0 up to p2
        double dz = 0, limit = 0;           // swl: its step and the kernel sum taken as the surface
        double height = 0, distLimit = 0;   // maxz: the column above p0 and its radius
        double computeDt = -1, computeStart = 0, computeEnd = -1;
        bool output = false;
        double outputDt = -1, outputStart = 0, outputEnd = -1;
        double nextCompute = 0, nextOutput = 0;
        bool computed = false;
        Vec3d value{0, 0, 0};               // velocity, or the surface point of a swl gauge
        std::vector<std::string> rows;
    };

private:
    bool twoD_ = false;  // maxz columns are strips in 2-D
    std::vector<Gauge> gauges_;
    std::vector<double> sums_;
    std::vector<Vec3d> points_, vels_;
};

}  // namespace coast::sph
