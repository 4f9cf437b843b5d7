#include "ins/loose.h"

#include "common/error.h"
#include "common/output.h"
#include "ins/earth.h"
#include "ins/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

namespace verstak::ins {

namespace {

constexpr int kN = 15, kM = 6;
constexpr int kPos = 0, kVel = 3, kAtt = 6, kAccBias = 9, kGyroBias = 12;
using State = Eigen::Matrix<double, kN, 1>;
using Matrix = Eigen::Matrix<double, kN, kN>;
using MVector = Eigen::Matrix<double, kM, 1>;
using MMatrix = Eigen::Matrix<double, kM, kM>;
using Clock = std::chrono::steady_clock;

double nsBetween(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::nano>(b - a).count();
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a)
{
    Eigen::Matrix3d m;
    m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return m;
}

/// North, east, down offset of (lat, lon, h) from the reference point, m (small areas).
Eigen::Vector3d nedOffset(double lat, double lon, double h, double refLat, double refLon, double refH)
{
    return {(lat - refLat) * (meridianRadius(refLat) + refH),
            (lon - refLon) * (transverseRadius(refLat) + refH) * std::cos(refLat), -(h - refH)};
}

bool insideOutage(double t, const std::vector<Outage>& outages, std::size_t& which)
{
    for (std::size_t i = 0; i < outages.size(); ++i)
        if (t >= outages[i].start && t < outages[i].end)
        {
            which = i;
            return true;
        }
    return false;
}

/// The error-state filter over a strapdown solution.
class LooseFilter
{
public:
    LooseFilter(const NavState& initial, const Eigen::Vector3d& gyroBias, const LooseFilterSpec& spec)
        : ins_(initial), spec_(spec), gyroBias_(gyroBias),
          indicator_(10, kM, 1e-4)
    {
        State sigma;
        sigma << 0.1, 0.1, 0.1, 0.05, 0.05, 0.05, spec.tiltSigma, spec.tiltSigma, spec.headingSigma,
            Eigen::Vector3d::Constant(spec.accelBiasSigma), Eigen::Vector3d::Constant(spec.gyroBiasSigma);
        P_ = sigma.cwiseAbs2().asDiagonal();
    }

    void propagate(const ImuIncrement& raw, LooseCost& cost)
    {
        ImuIncrement inc = raw;
        inc.dtheta -= gyroBias_ * inc.dt;
        inc.dv -= accelBias_ * inc.dt;
        const auto a = Clock::now();
        ins_.step(inc);
        const auto b = Clock::now();
        const double dt = inc.dt;
        const NavState& s = ins_.state();
        const Eigen::Matrix3d C = s.C();
        const Eigen::Vector3d wie = earthRateNed(s.lat), wen = transportRateNed(s.lat, s.h, s.v);
        Matrix F = Matrix::Zero();
        F.block<3, 3>(kPos, kVel).setIdentity();
        F.block<3, 3>(kVel, kVel) = -skew(2.0 * wie + wen);
        F.block<3, 3>(kVel, kAtt) = skew(ins_.specificForceNed());
        F.block<3, 3>(kVel, kAccBias) = C;
        F(kVel + 2, kPos + 2) = 3.086e-6; // normal gravity grows downwards: the unstable vertical channel
        F.block<3, 3>(kAtt, kAtt) = -skew(wie + wen);
        F.block<3, 3>(kAtt, kGyroBias) = -C;
        const Matrix Phi = Matrix::Identity() + F * dt + 0.5 * F * F * dt * dt;
        State q;
        q << Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(spec_.accelNoise * spec_.accelNoise),
            Eigen::Vector3d::Constant(spec_.gyroNoise * spec_.gyroNoise),
            Eigen::Vector3d::Constant(spec_.accelBiasWalk * spec_.accelBiasWalk),
            Eigen::Vector3d::Constant(spec_.gyroBiasWalk * spec_.gyroBiasWalk);
        if (!spec_.feedback)
            x_ = Phi * x_;
        P_ = Phi * P_ * Phi.transpose();
        if (spec_.adaptive && !spec_.adaptiveSpec.adaptR && innovationCount_ > 0)
        {
            // Eq. (17): the process noise is K E[u uᵀ] Kᵀ, spread over the aiding interval.
            const MMatrix Cu = innovationSum_ / static_cast<double>(innovationCount_);
            P_ += lastGain_ * Cu * lastGain_.transpose() * (dt / aidingPeriod_);
        }
        else
            P_ += Matrix(q.asDiagonal()) * dt;
        P_ = 0.5 * (P_ + P_.transpose()).eval();
        const auto c = Clock::now();
        cost.mechanisationNs += nsBetween(a, b);
        cost.predictionNs += nsBetween(b, c);
        ++cost.steps;
        if (!P_.allFinite() || !x_.allFinite() || !s.v.allFinite())
            throw NumericError("the INS solution is no longer finite at t = " + formatNumber(s.t, 6) + " s");
    }

    struct Update
    {
        MVector innovation, sigma;
        double nis = 0.0;
        bool firing = false;
    };

    /// Update with the GNSS fix moved to the solution's time by its velocity.
    Update update(const GnssFix& fix, const GnssFix& reference, double aidingPeriod, LooseCost& cost)
    {
        const auto a = Clock::now();
        aidingPeriod_ = aidingPeriod;
        const NavState& s = ins_.state();
        const double lead = s.t - fix.t;
        MVector z;
        z.head<3>() = nedOffset(s.lat, s.lon, s.h, reference.lat, reference.lon, reference.h) -
                      (nedOffset(fix.lat, fix.lon, fix.h, reference.lat, reference.lon, reference.h) + fix.v * lead);
        z.tail<3>() = s.v - fix.v;
        Eigen::Matrix<double, kM, kN> H = Eigen::Matrix<double, kM, kN>::Zero();
        H.block<3, 3>(0, kPos).setIdentity();
        H.block<3, 3>(3, kVel).setIdentity();
        MMatrix R = MMatrix::Zero();
        for (int i = 0; i < 3; ++i)
        {
            R(i, i) = std::pow(std::max(fix.sigmaPosition(i), spec_.positionFloor), 2);
            R(3 + i, 3 + i) = std::pow(std::max(fix.sigmaVelocity(i), spec_.velocityFloor), 2);
        }
        Update u;
        u.innovation = z - H * x_;
        const Eigen::Matrix<double, kN, kM> PH = P_ * H.transpose();
        if (spec_.adaptive && spec_.adaptiveSpec.adaptR && innovationCount_ >= static_cast<std::size_t>(kM) + 2)
        {
            // R̂ = E[u uᵀ] − H P⁻ Hᵀ (Mehra) over the window, at least the receiver's diagonal / 10.
            const MMatrix Cu = innovationSum_ / static_cast<double>(innovationCount_);
            MMatrix Ra = Cu - H * PH;
            Ra = 0.5 * (Ra + Ra.transpose()).eval();
            for (int i = 0; i < kM; ++i)
                Ra(i, i) = std::max(Ra(i, i), 0.1 * R(i, i));
            // Keep it positive definite: the off-diagonal terms only as far as the diagonal allows.
            Eigen::SelfAdjointEigenSolver<MMatrix> eig(Ra);
            if (eig.eigenvalues().minCoeff() > 0.0)
                R = Ra;
            else
                R = Ra.diagonal().asDiagonal();
        }
        const MMatrix S = H * PH + R;
        const MMatrix Sinv = S.inverse();
        const Eigen::Matrix<double, kN, kM> K = PH * Sinv;
        u.nis = u.innovation.dot(Sinv * u.innovation);
        u.sigma = S.diagonal().cwiseSqrt();
        x_ += K * u.innovation;
        const Matrix IKH = Matrix::Identity() - K * H;
        P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
        P_ = 0.5 * (P_ + P_.transpose()).eval();
        lastGain_ = K;
        const MMatrix product = u.innovation * u.innovation.transpose();
        innovationSum_ += product;
        ++innovationCount_;
        products_.push_back(product);
        if (spec_.adaptiveSpec.window > 0 && products_.size() > static_cast<std::size_t>(spec_.adaptiveSpec.window))
        {
            innovationSum_ -= products_.front();
            products_.pop_front();
            --innovationCount_;
        }
        if (spec_.feedback)
            feedBack();
        u.firing = indicator_.add(u.nis);
        cost.updateNs += nsBetween(a, Clock::now());
        ++cost.updates;
        return u;
    }

    /// The solution with the estimated errors taken out (closed loop: the INS itself).
    NavState corrected() const
    {
        NavState s = ins_.state();
        if (spec_.feedback)
            return s;
        applyCorrection(s, x_);
        return s;
    }
    const Matrix& P() const { return P_; }
    /// Bias estimates: the compensation applied plus, open loop, the filter's residual.
    Eigen::Matrix<double, 6, 1> biases() const
    {
        Eigen::Matrix<double, 6, 1> b;
        b << accelBias_ + x_.segment<3>(kAccBias), gyroBias_ + x_.segment<3>(kGyroBias);
        return b;
    }

private:
    static void applyCorrection(NavState& s, const State& x)
    {
        s.lat -= x(kPos) / (meridianRadius(s.lat) + s.h);
        s.lon -= x(kPos + 1) / ((transverseRadius(s.lat) + s.h) * std::cos(s.lat));
        s.h += x(kPos + 2);
        s.v -= x.segment<3>(kVel);
        // Ĉ = (I − [ψ×]) C, so C = (I + [ψ×]) Ĉ.
        s.q = (rotationQuaternion(x.segment<3>(kAtt)) * s.q).normalized();
    }

    void feedBack()
    {
        applyCorrection(ins_.state(), x_);
        accelBias_ += x_.segment<3>(kAccBias);
        gyroBias_ += x_.segment<3>(kGyroBias);
        x_.setZero();
    }

    Strapdown ins_;
    LooseFilterSpec spec_;
    Eigen::Vector3d accelBias_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyroBias_;
    State x_ = State::Zero();
    Matrix P_;
    Eigen::Matrix<double, kN, kM> lastGain_ = Eigen::Matrix<double, kN, kM>::Zero();
    MMatrix innovationSum_ = MMatrix::Zero();
    std::size_t innovationCount_ = 0;
    std::deque<MMatrix> products_;
    double aidingPeriod_ = 1.0;
    DivergenceIndicator indicator_;
};

struct Start
{
    std::size_t first = 0;      ///< first IMU sample used
    NavState initial;
    Eigen::Vector3d gyroBias = Eigen::Vector3d::Zero();
};

/// Index of the first IMU sample at or after t (samples.size() if none).
std::size_t sampleAtOrAfter(const std::vector<ImuSample>& samples, double t)
{
    return static_cast<std::size_t>(
        std::lower_bound(samples.begin(), samples.end(), t, [](const ImuSample& s, double v) { return s.t < v; }) -
        samples.begin());
}

Start align(const ImuLog& imu, const GnssLog& gnss, const AlignmentSpec& spec)
{
    const GnssFix& first = gnss.fixes.front();
    Start start;
    start.first = sampleAtOrAfter(imu.samples, first.t);
    const double t0 = start.first < imu.samples.size() ? imu.samples[start.first].t : 0.0;
    const std::size_t end = sampleAtOrAfter(imu.samples, t0 + spec.staticSeconds);
    if (start.first >= imu.samples.size() || end - start.first < 10 || end >= imu.samples.size())
        throw InputError(imu.source, "the IMU log does not cover the " + formatNumber(spec.staticSeconds) +
                                         " s of alignment after the first GNSS fix (" + formatNumber(first.t, 12) +
                                         " s)");
    for (const GnssFix& f : gnss.fixes)
        if (f.t <= t0 + spec.staticSeconds && f.v.head<2>().norm() > spec.motionSpeed)
            throw InputError(gnss.source, "the receiver moves at " + formatNumber(f.v.head<2>().norm(), 3) +
                                              " m/s " + formatNumber(f.t - t0, 4) +
                                              " s after the start, inside the static alignment (alignment.static_s)");
    Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
    for (std::size_t i = start.first; i < end; ++i)
    {
        accel += imu.samples[i].accel;
        gyro += imu.samples[i].gyro;
    }
    accel /= static_cast<double>(end - start.first);
    gyro /= static_cast<double>(end - start.first);

    NavState& s = start.initial;
    s.t = t0;
    s.lat = first.lat;
    s.lon = first.lon;
    s.h = first.h;
    const bool gyrocompass = spec.heading == HeadingAlignment::Gyrocompass;
    s.q = alignAtRest(accel, gyro, gyrocompass ? HeadingSource::Gyrocompass : HeadingSource::Given,
                      spec.heading == HeadingAlignment::Given ? spec.givenHeading : 0.0);
    // With the heading known otherwise, what the gyros measure at rest beyond the Earth
    // rate is their bias (MEMS biases are some 50 times the Earth rate).
    if (!gyrocompass)
        start.gyroBias = gyro - s.C().transpose() * earthRateNed(s.lat);
    if (spec.heading != HeadingAlignment::GnssVelocity)
        return start;

    // Free-inertial from heading 0 until fitSeconds into the motion; the velocity change
    // since the motion began, INS against GNSS, gives the heading.
    auto moving = std::find_if(gnss.fixes.begin(), gnss.fixes.end(), [&](const GnssFix& f) {
        return f.t > t0 + spec.staticSeconds && f.v.head<2>().norm() > spec.motionSpeed;
    });
    if (moving == gnss.fixes.end())
        throw InputError(gnss.source, "the receiver never moves faster than " + formatNumber(spec.motionSpeed) +
                                          " m/s: no heading from the GNSS velocity (give alignment.heading_deg)");
    const double tm = moving->t, tEnd = tm + spec.fitSeconds;
    Strapdown free(s);
    std::vector<Eigen::Vector2d> insDelta, gnssDelta;
    Eigen::Vector2d insAtMotion = Eigen::Vector2d::Zero();
    bool haveMotion = false;
    auto fix = moving;
    for (std::size_t k = start.first + 1; k < imu.samples.size() && imu.samples[k].t <= tEnd; ++k)
    {
        ImuIncrement inc = incrementBetween(imu.samples[k - 1], imu.samples[k]);
        inc.dtheta -= start.gyroBias * inc.dt;
        free.step(inc);
        if (!haveMotion && free.state().t >= tm)
        {
            insAtMotion = free.state().v.head<2>();
            haveMotion = true;
        }
        while (fix != gnss.fixes.end() && fix->t <= free.state().t)
        {
            if (haveMotion)
            {
                insDelta.push_back(free.state().v.head<2>() - insAtMotion);
                gnssDelta.push_back(fix->v.head<2>() - moving->v.head<2>());
            }
            ++fix;
        }
    }
    if (insDelta.size() < 3)
        throw InputError(gnss.source, "too few GNSS fixes in the " + formatNumber(spec.fitSeconds) +
                                          " s after the motion starts to fit the heading");
    const double heading = fitHeading(insDelta, gnssDelta);
    s.q = alignAtRest(accel, gyro, HeadingSource::Given, heading);
    start.gyroBias = gyro - s.C().transpose() * earthRateNed(s.lat);
    return start;
}

std::array<double, 3> toArray(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

} // namespace

double fitHeading(const std::vector<Eigen::Vector2d>& ins, const std::vector<Eigen::Vector2d>& gnss)
{
    double cross = 0.0, dot = 0.0;
    for (std::size_t i = 0; i < ins.size() && i < gnss.size(); ++i)
    {
        cross += ins[i].x() * gnss[i].y() - ins[i].y() * gnss[i].x();
        dot += ins[i].dot(gnss[i]);
    }
    return std::atan2(cross, dot);
}

LooseRun runLoose(const ImuLog& imu, const GnssLog& gnss, const AlignmentSpec& alignment,
                  const LooseFilterSpec& filterSpec, const std::vector<Outage>& outages, double recordRate,
                  Progress* progress, double progressStart, double progressSpan)
{
    if (imu.samples.size() < 2)
        throw InputError(imu.source, "the IMU log has fewer than two samples");
    if (gnss.fixes.empty())
        throw InputError(gnss.source, "the GNSS log has no fixes");
    const Start start = align(imu, gnss, alignment);
    const double t0 = start.initial.t;
    const GnssFix& reference = gnss.fixes.front();
    for (const Outage& o : outages)
        if (o.end > gnss.fixes.back().t - t0)
            throw InputError(gnss.source, "the outage " + formatNumber(o.start) + "…" + formatNumber(o.end) +
                                              " s ends after the last GNSS fix (" +
                                              formatNumber(gnss.fixes.back().t - t0, 5) + " s)");
    LooseRun run;
    run.startTime = t0;
    run.initialHeading = start.initial.euler()(2);
    LooseFilter filter(start.initial, start.gyroBias, filterSpec);

    run.outages.resize(outages.size());
    std::vector<double> positionSquares(outages.size(), 0.0), velocitySquares(outages.size(), 0.0);
    for (std::size_t i = 0; i < outages.size(); ++i)
        run.outages[i].outage = outages[i];
    double aidedSquares = 0.0;
    int aided = 0;
    const double period = gnss.fixes.size() > 1 ? (gnss.fixes.back().t - gnss.fixes.front().t) /
                                                      static_cast<double>(gnss.fixes.size() - 1)
                                                : 1.0;
    const double overhead = clockOverheadNs();
    auto fix = std::upper_bound(gnss.fixes.begin(), gnss.fixes.end(), t0,
                                [](double t, const GnssFix& f) { return t < f.t; });
    double nextRecord = 0.0;
    bool wasFiring = false;
    const std::size_t total = imu.samples.size() - start.first;
    LooseRecord& rec = run.record;
    for (std::size_t k = start.first + 1; k < imu.samples.size(); ++k)
    {
        filter.propagate(incrementBetween(imu.samples[k - 1], imu.samples[k]), run.cost);
        const double t = imu.samples[k].t;
        // The fixes up to this sample (a fix between two samples is used at the later one).
        for (; fix != gnss.fixes.end() && fix->t <= t; ++fix)
        {
            const double tRel = fix->t - t0;
            const NavState s = filter.corrected();
            const Eigen::Vector3d offset = nedOffset(s.lat, s.lon, s.h, fix->lat, fix->lon, fix->h) - s.v * (t - fix->t);
            const double dPos = offset.head<2>().norm(), dVel = (s.v - fix->v).head<2>().norm();
            std::size_t which = 0;
            if (insideOutage(tRel, outages, which))
            {
                OutageMetrics& m = run.outages[which];
                ++m.epochs;
                m.maxPosition = std::max(m.maxPosition, dPos);
                m.maxVelocity = std::max(m.maxVelocity, dVel);
                m.endPosition = dPos;
                m.time.push_back(tRel);
                m.positionError.push_back(dPos);
                m.velocityError.push_back(dVel);
                const Eigen::Vector3d at = nedOffset(s.lat, s.lon, s.h, reference.lat, reference.lon, reference.h) -
                                           s.v * (t - fix->t);
                m.track.push_back({at.x(), at.y()});
                positionSquares[which] += dPos * dPos;
                velocitySquares[which] += dVel * dVel;
                continue;
            }
            run.maxAidedDistance = std::max(run.maxAidedDistance, dPos);
            aidedSquares += dPos * dPos;
            ++aided;
            const auto u = filter.update(*fix, reference, period, run.cost);
            rec.updateTime.push_back(tRel);
            std::array<double, 6> inn{}, sig{};
            for (int i = 0; i < kM; ++i)
            {
                inn[static_cast<std::size_t>(i)] = u.innovation(i);
                sig[static_cast<std::size_t>(i)] = u.sigma(i);
            }
            rec.innovation.push_back(inn);
            rec.innovationSigma.push_back(sig);
            rec.nis.push_back(u.nis);
            if (u.firing && !wasFiring)
                rec.divergenceEvents.push_back(tRel);
            wasFiring = u.firing;
        }
        if (t - t0 >= nextRecord || k + 1 == imu.samples.size())
        {
            nextRecord += 1.0 / recordRate;
            const NavState s = filter.corrected();
            const Eigen::Matrix<double, kN, kN>& P = filter.P();
            rec.t.push_back(t - t0);
            rec.position.push_back(toArray(nedOffset(s.lat, s.lon, s.h, reference.lat, reference.lon, reference.h)));
            rec.velocity.push_back(toArray(s.v));
            rec.attitude.push_back(toArray(s.euler()));
            rec.sigma.push_back({std::sqrt(P(kPos, kPos)), std::sqrt(P(kPos + 1, kPos + 1)),
                                 std::sqrt(P(kAtt + 2, kAtt + 2))});
            const auto b = filter.biases();
            rec.bias.push_back({b(0), b(1), b(2), b(3), b(4), b(5)});
        }
        if (progress && (k - start.first) % 2048 == 0)
            progress->report(progressStart + progressSpan * static_cast<double>(k - start.first) / static_cast<double>(total),
                             "loosely coupled GNSS/INS filter");
    }
    for (std::size_t i = 0; i < outages.size(); ++i)
    {
        OutageMetrics& m = run.outages[i];
        if (m.epochs == 0)
            throw InputError(gnss.source, "no GNSS fix inside the outage " + formatNumber(outages[i].start) + "…" +
                                              formatNumber(outages[i].end) + " s (the log is shorter?)");
        m.rmsPosition = std::sqrt(positionSquares[i] / m.epochs);
        m.rmsVelocity = std::sqrt(velocitySquares[i] / m.epochs);
    }
    run.rmsAidedDistance = aided > 0 ? std::sqrt(aidedSquares / aided) : 0.0;
    LooseCost& c = run.cost;
    c.mechanisationNs = std::max(0.0, c.mechanisationNs / static_cast<double>(std::max(1L, c.steps)) - overhead);
    c.predictionNs = std::max(0.0, c.predictionNs / static_cast<double>(std::max(1L, c.steps)) - overhead);
    c.updateNs = std::max(0.0, c.updateNs / static_cast<double>(std::max(1L, c.updates)) - overhead);
    return run;
}

} // namespace verstak::ins
