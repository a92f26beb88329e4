#pragma once
// Private to the element sets: the statuses of a set's elements, kept in a lazy cache entry of
// the State, so that the several readers of one state (the run's plausibility checks, the
// recorder, the load cells, the scene) compute them once. Simbody clears the entry's validity
// whenever the force subsystem's stage falls below the entry's stage: a Velocity entry when q or
// u change, a Dynamics entry also when time, z or a discrete variable changes.

#include <SimTKsimbody.h>

#include <vector>

namespace hsm::detail {

template <class Status>
class StatusCache {
public:
    explicit StatusCache(SimTK::Stage dependsOn) : dependsOn_(dependsOn) {}

    /// Called from the set's realizeTopology().
    void allocate(SimTK::State& s, SimTK::SubsystemIndex ss) const
    {
        ss_ = ss;
        index_ = s.allocateLazyCacheEntry(ss, dependsOn_, new SimTK::Value<std::vector<Status>>());
    }

    /// Every element's status in `out`: the stored ones if valid, else compute(v) fills them
    /// (and they are stored when the state is realised as far as the entry's stage).
    template <class Compute>
    void read(const SimTK::State& s, std::vector<Status>& out, Compute&& compute) const
    {
        if (!usable(s)) {
            compute(out);
            return;
        }
        std::vector<Status>& v = SimTK::Value<std::vector<Status>>::updDowncast(s.updCacheEntry(ss_, index_)).upd();
        if (!s.isCacheValueRealized(ss_, index_)) {
            compute(v);
            s.markCacheValueRealized(ss_, index_);
        }
        out = v;
    }

    /// read() for a set of n elements whose statuses come one by one from status(i) after
    /// prepare() (the set reading its bodies' kinematics once).
    template <class Prepare, class One>
    void readEach(const SimTK::State& s, std::vector<Status>& out, size_t n, Prepare&& prepare, One&& status) const
    {
        read(s, out, [&](std::vector<Status>& v) {
            v.resize(n);
            if (n == 0) return;
            prepare();
            for (size_t i = 0; i < n; ++i) v[i] = status(static_cast<int>(i));
        });
    }

    /// Element i's stored status, or null if none is valid for this state.
    const Status* find(const SimTK::State& s, int i) const
    {
        if (!usable(s) || !s.isCacheValueRealized(ss_, index_)) return nullptr;
        return &SimTK::Value<std::vector<Status>>::downcast(s.getCacheEntry(ss_, index_)).get().at(i);
    }

private:
    /// Allocated, and the state realised as far as the entry's stage.
    bool usable(const SimTK::State& s) const { return index_.isValid() && s.getSubsystemStage(ss_) >= dependsOn_; }

    const SimTK::Stage dependsOn_;
    // Set in realizeTopology(), which Simbody calls on the const implementation.
    mutable SimTK::SubsystemIndex ss_;
    mutable SimTK::CacheEntryIndex index_;
};

}  // namespace hsm::detail
