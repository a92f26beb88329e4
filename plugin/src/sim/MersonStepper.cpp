#include "hsm/sim/MersonStepper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <stdexcept>

using namespace SimTK;

namespace hsm {
namespace {

// The step-size controller's constants (see the header's Theory).
constexpr double kSafety = 0.9, kMinShrink = 0.1, kMaxGrow = 5;
constexpr double kShrinkAtLeast = 0.9, kGrowAtLeast = 1.2;
constexpr double kShortenedStop = 0.95, kReachStop = 1.001;
// The PI controller's (the header's Theory): integral gain beta, proportional exponent alpha for an
// error estimate of order h^4, and the floor of the remembered error ratio (DOPRI5's facold).
constexpr double kPiBeta = 0.08, kPiAlpha = 0.25 - 0.75 * kPiBeta, kPiErrorFloor = 1e-4;
constexpr double kWorthProjecting = 16;  // 2^p for the method's error order p = 4

double rms(const double* v, int n)
{
    double a = 0;
    for (int i = 0; i < n; ++i) a += v[i] * v[i];
    return n > 0 ? std::sqrt(a / n) : 0;
}

// 1 / max(|v|, 1/w): a relative measure for large values, an absolute one (in units of 1/w) for small.
// Written as Simbody rounds it (w itself, not 1/(1/w), and the test |v| w > 1), so that the two
// integrators' error norms agree to the last bit and they take the same steps.
void errorScale(const double* v, const Vector& w, std::vector<double>& out)
{
    out.resize(w.size());
    for (int i = 0; i < w.size(); ++i) {
        const double a = std::abs(v[i]);
        out[i] = a * w[i] > 1 ? 1 / a : w[i];
    }
}

}  // namespace

MersonStepper::Failure::Failure(double time, std::string cause, char worstKind, int worstIndex,
                                std::shared_ptr<const State> trial)
    : std::runtime_error([&] {
          char when[40];
          std::snprintf(when, sizeof when, "%.17g", time);
          return std::string("Integrator step failed at time ") + when + " apparently because: " + cause;
      }()),
      time(time), cause(std::move(cause)), worstKind(worstKind), worstIndex(worstIndex), trial(std::move(trial))
{
}

MersonStepper::MersonStepper(const System& system, const MersonStepperOptions& options)
    : system_(system), options_(options), consTol_(0.1 * options.accuracy)
{
    if (!(options.accuracy > 0)) throw std::invalid_argument("MersonStepper: the accuracy must be positive");
}

bool MersonStepper::supports(const System& system, const State& state)
{
    system.realize(state, Stage::Time);  // what the scheduled-event queries need
    if (state.getNEventTriggers() > 0 || system.hasTimeAdvancedEvents()) return false;
    double t = Infinity;
    Array_<EventId> ids;
    system.calcTimeOfNextScheduledEvent(state, t, ids, true);
    if (t < Infinity) return false;
    system.calcTimeOfNextScheduledReport(state, t, ids, true);
    return !(t < Infinity);
}

void MersonStepper::prescribeAndRealizeVelocity(State& s) const
{
    system_.realize(s, Stage::Time);
    system_.prescribeQ(s);
    system_.realize(s, Stage::Position);
    system_.prescribeU(s);
    system_.realize(s, Stage::Velocity);
}

void MersonStepper::prescribeAndProject(const ProjectOptions& opt)
{
    ProjectResults res;
    Vector noErrorEstimate;
    system_.realize(state_, Stage::Time);
    system_.prescribeQ(state_);
    system_.realize(state_, Stage::Position);
    system_.projectQ(state_, noErrorEstimate, opt, res);
    system_.prescribeU(state_);
    system_.realize(state_, Stage::Velocity);
    res.clear();
    system_.projectU(state_, noErrorEstimate, opt, res);
}

void MersonStepper::initialize(const State& initial)
{
    state_ = initial;
    // As Simbody's Integrator::initialize: projected even when already within the tolerance, with
    // full Newton, and not confined to the neighbourhood. A state that is within the tolerance but
    // not exactly on the constraints (one read from a settled-state file) then starts both
    // integrators from the same point, and they take the same steps.
    ProjectOptions opt(consTol_);
    opt.setOption(ProjectOptions::ForceProjection);
    opt.setOption(ProjectOptions::ForceFullNewton);
    prescribeAndProject(opt);
    const int n = state_.getNY();
    for (auto* v : {&y0_, &f0_, &f1_, &f2_, &f3_, &f4_, &yhat_, &y1_, &ytmp_, &err_, &yA_, &fA_}) v->assign(n, 0.0);
    finishStep();
    tA_ = t_;
    qErr_.resize(state_.getNQ());
    uErr_.resize(state_.getNU());
    dqu_.resize(state_.getNU());
    dqw_.resize(state_.getNQ());
    ePrev_ = kPiErrorFloor;
    lastRejected_ = false;
    h_ = system_.getDefaultTimeScale() / 10;  // rounded as Simbody rounds it (0.1 * 0.1 is not 0.01)
    if (options_.maxStep > 0) h_ = std::min(h_, options_.maxStep);
    if (options_.minStep > 0) h_ = std::max(h_, options_.minStep);
}

void MersonStepper::evaluate(double t, const std::vector<double>& y, std::vector<double>& f)
{
    state_.updTime() = t;
    std::copy(y.begin(), y.end(), &state_.updY()[0]);
    prescribeAndRealizeVelocity(state_);
    system_.realize(state_, Stage::Acceleration);
    ++realizations_;
    const Vector& ydot = state_.getYDot();
    std::copy(&ydot[0], &ydot[0] + ydot.size(), f.begin());
}

bool MersonStepper::project()
{
    const int nq = state_.getNQ(), nu = state_.getNU();
    // Simbody's limit: a constraint error beyond it is not projected (the Newton iteration would be
    // far from its quadratic regime); the step fails instead.
    const double limit = std::max(2 * consTol_, std::sqrt(consTol_));
    ProjectOptions opt(consTol_);
    opt.setProjectionLimit(limit);
    opt.setOption(ProjectOptions::LocalOnly);
    opt.setOption(ProjectOptions::DontThrow);
    ProjectResults res;
    std::copy(err_.begin(), err_.begin() + nq, &qErr_[0]);
    system_.projectQ(state_, qErr_, opt, res);
    if (res.getExitStatus() != ProjectResults::Succeeded) return false;
    std::copy(&qErr_[0], &qErr_[0] + nq, err_.begin());
    system_.prescribeU(state_);
    system_.realize(state_, Stage::Velocity);
    std::copy(err_.begin() + nq, err_.begin() + nq + nu, &uErr_[0]);
    res.clear();
    system_.projectU(state_, uErr_, opt, res);
    if (res.getExitStatus() != ProjectResults::Succeeded) return false;
    std::copy(&uErr_[0], &uErr_[0] + nu, err_.begin() + nq);
    return true;
}

double MersonStepper::errorNorm()
{
    const int nq = state_.getNQ(), nu = state_.getNU(), nz = state_.getNZ();
    // q through u space, where the weights are: |N W_u N+ e_q|.
    std::copy(err_.begin(), err_.begin() + nq, &qErr_[0]);
    system_.multiplyByNPInv(state_, qErr_, dqu_);
    const Vector& wu = state_.getUWeights();
    for (int i = 0; i < nu; ++i) dqu_[i] *= wu[i];
    system_.multiplyByN(state_, dqu_, dqw_);
    uTmp_.resize(nu);
    zTmp_.resize(nz);
    for (int i = 0; i < nu; ++i) uTmp_[i] = err_[nq + i] * uScale_[i];
    for (int i = 0; i < nz; ++i) zTmp_[i] = err_[nq + nu + i] * zScale_[i];
    norms_[0] = rms(&dqw_[0], nq);
    norms_[1] = rms(uTmp_.data(), nu);
    norms_[2] = rms(zTmp_.data(), nz);
    return std::max({norms_[0], norms_[1], norms_[2]});
}

std::pair<char, int> MersonStepper::worstComponent() const
{
    // From the last errorNorm()'s terms, which stay in their buffers until the next attempt.
    const auto largest = [](const double* v, int n) {
        int w = 0;
        for (int i = 1; i < n; ++i)
            if (!(std::abs(v[i]) <= std::abs(v[w]))) w = i;  // a NaN counts as the largest
        return w;
    };
    const double eq = norms_[0], eu = norms_[1], ez = norms_[2];
    if (!(eq < eu || eq < ez)) return {'q', largest(&dqw_[0], dqw_.size())};
    if (!(eu < ez)) return {'u', largest(uTmp_.data(), static_cast<int>(uTmp_.size()))};
    return {'z', largest(zTmp_.data(), static_cast<int>(zTmp_.size()))};
}

double MersonStepper::nextStepSize(double err, bool limited, double hTried)
{
    double h = options_.control == MersonStepControl::Simbody ? simbodyStepSize(err, limited) : piStepSize(err, limited, hTried);
    if (options_.minStep > 0) h = std::max(h, options_.minStep);
    if (options_.maxStep > 0) h = std::min(h, options_.maxStep);
    return h;
}

double MersonStepper::simbodyStepSize(double err, bool limited) const
{
    const double a = options_.accuracy;
    double h = !std::isfinite(err) ? kMinShrink * h_ : err == 0 ? kMaxGrow * h_ : kSafety * h_ * std::pow(a / err, 0.25);
    if (h > h_ && (limited || h < kGrowAtLeast * h_)) h = h_;
    if (h < h_) h = err <= a ? h_ : std::min(h, kShrinkAtLeast * h_);
    return std::clamp(h, kMinShrink * h_, kMaxGrow * h_);
}

double MersonStepper::piStepSize(double err, bool limited, double hTried)
{
    const double e = err / options_.accuracy;
    if (!std::isfinite(e) || e > 1) {
        // From the step tried: a shortened step that failed must not be tried again at its own size.
        const double from = std::min(h_, hTried);
        lastRejected_ = true;
        return std::isfinite(e) ? std::max(kMinShrink, kSafety * std::pow(e, -kPiAlpha)) * from : kMinShrink * from;
    }
    double h = kSafety * h_ * std::pow(std::max(e, 1e-10), -kPiAlpha) * std::pow(ePrev_, kPiBeta);
    h = std::clamp(h, kMinShrink * h_, kMaxGrow * h_);
    if (lastRejected_ || limited) h = std::min(h, h_);
    if (!limited) ePrev_ = std::max(e, kPiErrorFloor);
    lastRejected_ = false;
    return h;
}

void MersonStepper::finishStep()
{
    system_.realize(state_, Stage::Acceleration);
    ++realizations_;
    // At the start of the next continuous interval, before anything (an interpolated row) realises
    // another state whose update values would be swapped in instead.
    state_.autoUpdateDiscreteVariables();
    const int n = state_.getNY();
    t_ = state_.getTime();
    std::copy(&state_.getY()[0], &state_.getY()[0] + n, y0_.begin());
    std::copy(&state_.getYDot()[0], &state_.getYDot()[0] + n, f0_.begin());
    atStepEnd_ = true;
}

void MersonStepper::interpolate(double t)
{
    if (!(t > tA_ && t <= t_))
        throw std::logic_error("MersonStepper::interpolate: t is not within the last step");
    if (t == t_ && atStepEnd_) return;
    // Cubic Hermite through (tA, yA, fA) and (tB, yB, fB), the last step's ends.
    const double h = t_ - tA_, th = (t - tA_) / h, th2 = th * th, th3 = th2 * th;
    const double c0 = 2 * th3 - 3 * th2 + 1, cf0 = h * (th3 - 2 * th2 + th), c1 = 3 * th2 - 2 * th3, cf1 = h * (th3 - th2);
    const int n = state_.getNY();
    Vector& y = state_.updY();
    for (int i = 0; i < n; ++i) y[i] = c0 * yA_[i] + cf0 * fA_[i] + c1 * y0_[i] + cf1 * f0_[i];
    state_.updTime() = t;
    atStepEnd_ = false;
    // Made consistent as a step's end is: prescribed, projected (quaternions normalised).
    ProjectOptions opt(consTol_);
    opt.setOption(ProjectOptions::LocalOnly);
    prescribeAndProject(opt);
    system_.realize(state_, Stage::Acceleration);
    ++realizations_;
}

void MersonStepper::restore(double t0)
{
    atStepEnd_ = false;
    state_.updTime() = t0;
    std::copy(y0_.begin(), y0_.end(), &state_.updY()[0]);
    try {
        prescribeAndRealizeVelocity(state_);
    } catch (const std::exception&) {
        // it was realised before this step; the caller gets the step's failure, not this one
    }
}

void MersonStepper::fail(double t, const std::string& why, bool withWorst, std::shared_ptr<const State> trial) const
{
    const std::pair<char, int> worst = withWorst ? worstComponent() : std::pair<char, int>{0, -1};
    throw Failure(t, why, worst.first, worst.second, std::move(trial));
}

bool MersonStepper::step(double tStop)
{
    // y0_ and f0_ hold the last step's end (finishStep()); state_ may show an interpolated row.
    const double t0 = t_;
    if (!(tStop > t0)) return true;
    const int n = state_.getNY(), nq = state_.getNQ(), nu = state_.getNU();
    errorScale(y0_.data() + nq, state_.getUWeights(), uScale_);
    errorScale(y0_.data() + nq + nu, state_.getZWeights(), zScale_);
    std::string lastFailure;  // what the last failed attempt found
    bool lastFailedErrorTest = false;
    char buf[160];
    for (;;) {
        bool limited = false;
        double t1;
        if (tStop < t0 + kShortenedStop * h_) {
            limited = true;
            t1 = tStop;
        } else if (tStop > t0 + kReachStop * h_) {
            t1 = t0 + h_;
        } else {
            t1 = tStop;
        }
        if (!(t1 > t0)) {
            restore(t0);
            std::snprintf(buf, sizeof buf, "the step size fell to %.3g s, too small to advance the time", h_);
            fail(t0, buf + (lastFailure.empty() ? std::string() : " (last failure: " + lastFailure + ")"), false, nullptr);
        }
        const double h = t1 - t0;
        ++stepsAttempted_;
        double err;
        try {
            for (int i = 0; i < n; ++i) ytmp_[i] = y0_[i] + h / 3 * f0_[i];
            evaluate(t0 + h / 3, ytmp_, f1_);
            for (int i = 0; i < n; ++i) ytmp_[i] = y0_[i] + h / 6 * (f0_[i] + f1_[i]);
            evaluate(t0 + h / 3, ytmp_, f2_);
            for (int i = 0; i < n; ++i) ytmp_[i] = y0_[i] + h / 8 * (f0_[i] + 3 * f2_[i]);
            evaluate(t0 + h / 2, ytmp_, f3_);
            for (int i = 0; i < n; ++i) yhat_[i] = y0_[i] + h / 2 * (f0_[i] - 3 * f2_[i] + 4 * f3_[i]);
            evaluate(t1, yhat_, f4_);
            for (int i = 0; i < n; ++i) y1_[i] = y0_[i] + h / 6 * (f0_[i] + 4 * f3_[i] + f4_[i]);
            state_.updTime() = t1;
            std::copy(y1_.begin(), y1_.end(), &state_.updY()[0]);
            prescribeAndRealizeVelocity(state_);
            // The error of y1 as prescribed (a driven frame's q and u are set from their motion), as
            // Simbody takes it, rounded as Simbody rounds it.
            const Vector& y1 = state_.getY();
            for (int i = 0; i < n; ++i) err_[i] = 0.2 * std::abs(y1[i] - yhat_[i]);
            // As Simbody: an attempt whose error is more than 2^4 times the accuracy (a half step
            // would not have passed either) is rejected on its unprojected error; only one that
            // projection might rescue is projected, and then judged on the projected error.
            const double unprojected = errorNorm();
            const bool worthProjecting = unprojected <= kWorthProjecting * options_.accuracy;
            if (!worthProjecting || project()) {
                err = worthProjecting ? errorNorm() : unprojected;
                lastFailedErrorTest = true;
                if (std::isfinite(err)) {
                    if (err > options_.accuracy) {  // words only for a failure: this runs at every step
                        std::snprintf(buf, sizeof buf, "the error test failed: error %.3g times the accuracy",
                                      err / options_.accuracy);
                        lastFailure = buf;
                    }
                } else {
                    lastFailure = "the error test failed: the error estimate is not finite";
                }
            } else {
                err = Infinity;
                lastFailure = "the constraints could not be met";
                lastFailedErrorTest = false;
            }
        } catch (const std::exception& e) {
            err = Infinity;
            lastFailure = e.what();
            lastFailedErrorTest = false;
        }
        if (err <= options_.accuracy) {
            // The next step's f0, and the interpolant's end: a force element that refuses the
            // new state fails the attempt, as it would in a stage.
            std::swap(yA_, y0_);
            std::swap(fA_, f0_);
            try {
                finishStep();
            } catch (const std::exception& e) {
                std::swap(yA_, y0_);
                std::swap(fA_, f0_);
                err = Infinity;
                lastFailure = e.what();
                lastFailedErrorTest = false;
            }
        }
        if (err <= options_.accuracy) {
            tA_ = t0;
            h_ = nextStepSize(err, limited, h);
            ++stepsTaken_;
            return t1 == tStop;
        }
        ++errorTestFailures_;
        if (options_.minStep > 0 && h_ <= options_.minStep) {
            auto trial = std::make_shared<const State>(state_);
            restore(t0);
            std::snprintf(buf, sizeof buf, " at the minimum step size (%.3g s)", options_.minStep);
            fail(t0, lastFailure + buf, lastFailedErrorTest, std::move(trial));
        }
        h_ = nextStepSize(err, limited, h);
    }
}

void MersonStepper::stepTo(double tStop)
{
    while (!step(tStop)) {
    }
}

}  // namespace hsm
