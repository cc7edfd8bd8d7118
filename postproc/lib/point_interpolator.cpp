#include "point_interpolator.h"

#include <cmath>

#include <Eigen/Dense>

#include "large_buffer.h"

namespace coast::post {

void PointInterpolator::setParticles(const PartSnapshot& snap, const std::vector<uint32_t>& members,
                                     const std::vector<float>& mass, const std::vector<QueryBox>* reach) {
    snap_ = &snap;
    mass_ = &mass;
    const EquationOfState eos = EquationOfState::of(snap.info);
    grid_.build(snap.pos, members, kernel_.support(), reach);
    if (set_.pressure) {  // of the binned particles only: no query reads another's
        resizeLarge(press_, snap.size());
        const long nb = static_cast<long>(grid_.binned());
#pragma omp parallel for schedule(static) if (nb >= CellGrid::kParallelMembers)
        for (long s = 0; s < nb; ++s) {
            const uint32_t i = grid_.particleAt(static_cast<uint32_t>(s));
            press_[i] = eos.pressure(snap.rhop[i]);
        }
    }
}

KernelSums PointInterpolator::sums(const std::array<double, 3>& p) const {
    KernelSums s;
    forEachWeight(p, [&](uint32_t j, double volume, double w) {
        const float* v = &snap_->vel[3 * size_t(j)];
        const double speed = set_.speed ? std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]) : 0.0;
        s.add(volume, w, v, speed, snap_->rhop[j], set_.pressure ? double(press_[j]) : 0.0, set_.speed, set_.pressure);
    });
    return s;
}

PointValues shepardValues(const KernelSums& s, const InterpolationSettings& set) {
    PointValues v;
    v.kernelSum = s.kernelSum;
    v.valid = shepardApplies(s.kernelSum, set);
    if (v.valid) {
        for (int k = 0; k < 3; ++k) v.vel[k] = s.vel[k] / s.kernelSum;
        v.velMag = s.velMag / s.kernelSum;
        v.rhop = s.rhop / s.kernelSum;
        v.press = s.press / s.kernelSum;
    } else if (set.useDummy) {
        v.vel = {set.dummy, set.dummy, set.dummy};
        v.velMag = v.rhop = v.press = set.dummy;
    } else {
        v.vel = s.vel;
        v.velMag = s.velMag;
        v.rhop = s.rhop;
        v.press = s.press;
    }
    return v;
}

PointValues PointInterpolator::values(const std::array<double, 3>& p) const {
    PointValues v = shepardValues(sums(p), set_);
    if (v.valid && set_.correction == Correction::Linear) linearFit(p, v);
    return v;
}

bool PointInterpolator::linearFit(const std::array<double, 3>& p, PointValues& v) const {
    // Weighted least squares of f_j ≈ f + ∇f·(x_j − p) with weights V_j W_j; scaled by h for conditioning.
    using Mat = Eigen::Matrix4d;
    Mat m = Mat::Zero();
    Eigen::Matrix<double, 4, 6> rhs = Eigen::Matrix<double, 4, 6>::Zero();
    const double h = kernel_.h();
    forEachWeight(p, [&](uint32_t j, double volume, double w) {
        const double* q = &snap_->pos[3 * size_t(j)];
        const double vw = volume * w;
        Eigen::Vector4d b(1, (q[0] - p[0]) / h, set_.twoD ? 0 : (q[1] - p[1]) / h, (q[2] - p[2]) / h);
        m += vw * b * b.transpose();
        const float* vel = &snap_->vel[3 * size_t(j)];
        Eigen::Matrix<double, 1, 6> f;
        f << vel[0], vel[1], vel[2], std::sqrt(double(vel[0]) * vel[0] + double(vel[1]) * vel[1] + double(vel[2]) * vel[2]),
            snap_->rhop[j], set_.pressure ? press_[j] : 0.0f;
        rhs += vw * b * f;
    });
    if (set_.twoD) m(2, 2) = 1;  // y row unused in 2-D: keep the matrix regular
    Eigen::JacobiSVD<Mat> svd(m);
    const auto& sv = svd.singularValues();
    if (!(sv(3) > 1e-6 * sv(0))) return false;  // neighbours do not span the space: keep Shepard
    Eigen::Matrix<double, 4, 6> x = m.fullPivLu().solve(rhs);
    v.vel = {x(0, 0), x(0, 1), x(0, 2)};
    v.velMag = x(0, 3);
    v.rhop = x(0, 4);
    v.press = x(0, 5);
    return true;
}

}  // namespace coast::post
