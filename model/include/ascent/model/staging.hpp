#pragma once
// Staging: a vehicle as one stage, and the split of the launch mass between stages that maximises the
// ideal velocity.
#include "ascent/model/scenario.hpp"

#include <optional>
#include <vector>

namespace ascent::model {

/// The launch mass of every sub-rocket i (stage i and all above it with the payload), (4.88).
std::vector<double> subRocketLaunchMasses(const Vehicle& vehicle);

/// Ideal velocity of the whole vehicle, (4.9–4.13).
double idealVelocity(const Vehicle& vehicle);

/// The same masses as one stage, where all stages share Isp and ε; nullopt otherwise.
std::optional<Vehicle> singleStageEquivalent(const Vehicle& vehicle);

struct StagingOptimum {
    double idealVelocity = 0.0;
    std::vector<double> stageMasses;   ///< m_i = mE_i + mP_i [kg], lowest first
    std::vector<double> massRatios;    ///< μ_i
    std::vector<double> payloadRatios; ///< λ_i
    bool operator==(const StagingOptimum&) const = default;
};

/// The split of the given stage mass total (m0 − mPL) between the stages, each keeping its ε and Isp, that
/// maximises Σ Isp_i ln μ_i. Lagrange multipliers: μ_i = (Isp_i p − 1) / (Isp_i ε_i p), with p fixed by the
/// launch mass. A stage that cannot pay its way gets zero mass.
std::optional<StagingOptimum> optimalStaging(const Vehicle& vehicle);

struct StagingPoint {
    double upperStagesMass = 0.0; ///< mass of the stages above the first [kg] (m2 for two stages)
    double idealVelocity = 0.0;
    bool operator==(const StagingPoint&) const = default;
};

/// Ideal velocity as the stage mass moves between the first stage and those above it (same launch mass,
/// ε and Isp per stage; the upper stages keep their proportions). Two or more stages.
std::vector<StagingPoint> stagingSweep(const Vehicle& vehicle, int samples);

/// Three or more stages: the best ideal velocity for each mass of the stages above the first, that mass split
/// optimally between them (same launch mass, ε and Isp per stage); its highest point is optimalStaging().
/// Computed along the Lagrange multiplier p of the upper stages, uniformly spaced, so each point costs what
/// one of stagingSweep() does; the masses are spaced unevenly (closer where the curve rises steeply).
std::vector<StagingPoint> optimalUpperStagingSweep(const Vehicle& vehicle, int samples);

/// The vehicle with the given stage masses, each stage keeping its ε, Isp and mass flow.
Vehicle withStageMasses(const Vehicle& vehicle, const std::vector<double>& stageMasses);

} // namespace ascent::model
