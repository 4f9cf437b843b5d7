#include "ins/models.h"

namespace verstak::ins {

ChannelModel::Matrix ChannelModel::F(const ModelContext& c) const
{
    Matrix f = Matrix::Zero();
    f(0, 1) = -c.g;
    f(0, 3) = 1.0;
    f(1, 0) = 1.0 / c.R;
    f(1, 2) = 1.0;
    f(2, 2) = -grade.mu();
    return f;
}

ChannelModel::Matrix ChannelModel::Qc() const
{
    Matrix q = Matrix::Zero();
    q(0, 0) = grade.accelNoise * grade.accelNoise;
    q(1, 1) = grade.gyroNoise * grade.gyroNoise;
    q(2, 2) = 2.0 * grade.mu() * grade.markovSigma * grade.markovSigma;
    return q;
}

ChannelModel::HMatrix ChannelModel::H() const
{
    HMatrix h = HMatrix::Zero();
    h(0, 0) = 1.0;
    return h;
}

ChannelModel::State ChannelModel::forcing(const SensorGrade& truth) const
{
    State f = State::Zero();
    f(1) = truth.gyroBias;
    return f;
}

ChannelModel::State ChannelModel::initialSigma(double velocity, double tilt) const
{
    State s;
    s << velocity, tilt, std::hypot(grade.markovSigma, grade.gyroBias), grade.accelBias;
    return s;
}

PlatformModel::Matrix PlatformModel::F(const ModelContext& c) const
{
    Matrix f = Matrix::Zero();
    f(0, 3) = -c.g;
    f(0, 4) = c.aN;
    f(1, 2) = c.g;
    f(1, 4) = -c.aE;
    f(2, 1) = -1.0 / c.R;
    f(3, 0) = 1.0 / c.R;
    f(4, 0) = c.tanLat / c.R;
    for (int i = 0; i < 3; ++i)
    {
        f(2 + i, 5 + i) = 1.0;
        f(5 + i, 5 + i) = -grade.mu();
    }
    return f;
}

PlatformModel::Matrix PlatformModel::Qc() const
{
    Matrix q = Matrix::Zero();
    for (int i = 0; i < 2; ++i)
        q(i, i) = grade.accelNoise * grade.accelNoise;
    for (int i = 2; i < 5; ++i)
        q(i, i) = grade.gyroNoise * grade.gyroNoise;
    for (int i = 5; i < 8; ++i)
        q(i, i) = 2.0 * grade.mu() * grade.markovSigma * grade.markovSigma;
    return q;
}

PlatformModel::HMatrix PlatformModel::H() const
{
    HMatrix h = HMatrix::Zero();
    h(0, 0) = 1.0;
    h(1, 1) = 1.0;
    return h;
}

PlatformModel::State PlatformModel::forcing(const SensorGrade& truth) const
{
    State f = State::Zero();
    f(0) = truth.accelBias;
    f(1) = truth.accelBias;
    f(2) = f(3) = f(4) = truth.gyroBias;
    return f;
}

PlatformModel::State PlatformModel::initialSigma(double velocity, double tilt, double azimuth) const
{
    State s;
    const double drift = std::hypot(grade.markovSigma, grade.gyroBias);
    s << velocity, velocity, tilt, tilt, azimuth, drift, drift, drift;
    return s;
}

} // namespace verstak::ins
