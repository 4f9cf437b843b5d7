// Sampled PID controller in positional form, derivative on the measurement (first-order
// filtered, Td/10), anti-windup by back-calculation of the integral to the output limit,
// and bumpless transfer: track(op) makes the next output continue from op.
#pragma once

namespace verstak::column {

class Pid
{
public:
    struct Tuning
    {
        double kp = 1.0;       ///< output units per PV unit, ≥ 0
        double ti_s = 0.0;     ///< integral time, 0 = none
        double td_s = 0.0;     ///< derivative time, 0 = none
    };

    /// `directAction`: output rises when PV rises above SP (e.g. level → outlet valve).
    Pid(Tuning tuning, bool directAction, double opLow, double opHigh);

    /// One sample: returns the clamped output.
    double update(double sp, double pv, double dt_s);
    /// Manual/tracking: hold the output at op (clamped) and prime the integral so that the
    /// first update() at the same sp and pv returns op.
    void track(double op, double sp, double pv);
    /// New tuning without an output bump at the current sp/pv.
    void setTuning(Tuning tuning, double sp, double pv);
    void setLimits(double opLow, double opHigh);

    double output() const { return output_; }
    const Tuning& tuning() const { return tuning_; }
    double opLow() const { return low_; }
    double opHigh() const { return high_; }
    bool directAction() const { return direct_; }

private:
    double error(double sp, double pv) const { return direct_ ? pv - sp : sp - pv; }
    double proportional(double sp, double pv) const { return tuning_.kp * error(sp, pv); }

    Tuning tuning_;
    bool direct_;
    double low_, high_;
    double integral_ = 0.0;     ///< in output units (includes the bias)
    double derivative_ = 0.0;   ///< filtered derivative term, output units
    double lastPv_ = 0.0;
    bool primed_ = false;
    double output_ = 0.0;
};

} // namespace verstak::column
