#pragma once
// The U.S. Standard Atmosphere 1976 from sea level to 86 km: the air the aerodynamic forces (4.26–4.29),
// the Mach number (4.30), the Reynolds number (4.31) and the altitude thrust (4.22–4.25) need.

namespace ascent::model {

/// Ratio of specific heats of air κ [1], used for the speed of sound and in (4.33).
inline constexpr double airHeatCapacityRatio = 1.4;
/// Specific gas constant of sea-level air R = R* / M0 = 8314.32 / 28.9644 [J/(kg·K)], as the standard uses.
inline constexpr double airSpecificGasConstant = 8314.32 / 28.9644;
/// Sea-level pressure of the standard, the book's p0 in (4.22–4.25) [Pa].
inline constexpr double standardSeaLevelPressure = 101325.0;
/// The top of the modelled atmosphere: 86 km geometric altitude (84.852 km geopotential) [m].
inline constexpr double us1976TopAltitude = 86000.0;

/// The air at one altitude, SI units.
struct AtmosphereState {
    double temperature = 0.0;        ///< kinetic temperature T [K]
    double pressure = 0.0;           ///< p [Pa]
    double density = 0.0;            ///< ρ [kg/m³]
    double speedOfSound = 0.0;       ///< a [m/s]
    double dynamicViscosity = 0.0;   ///< μ [Pa·s]
    double kinematicViscosity = 0.0; ///< ν = μ / ρ [m²/s]; 0 where ρ = 0 (see us1976)
    bool operator==(const AtmosphereState&) const = default;
};

/// Geopotential altitude H = r0 z / (r0 + z), r0 = 6 356 766 m, from geometric altitude z ≥ 0 [m];
/// a negative z is taken as 0.
double geopotentialAltitude(double geometricAltitude);

/// The U.S. Standard Atmosphere 1976 at a geometric altitude [m].
///
/// 0 to 86 km: the seven layers of linear molecular-scale temperature in geopotential altitude, pressure from
/// hydrostatic equilibrium, density from the ideal gas law, speed of sound √(κ R T_M), dynamic viscosity by
/// Sutherland (β = 1.458e-6 kg/(m·s·K^½), S = 110.4 K) of the kinetic temperature; between 80 and 86 km the
/// kinetic temperature is T_M · M/M0 with the standard's molecular-weight ratios.
/// Below 0 m the state is that of 0 m. Above 86 km the model has no gas: pressure and density are 0, the
/// temperature, speed of sound and dynamic viscosity keep their 86 km values, and the kinematic viscosity is
/// reported as 0 rather than infinite. Every member is finite for every input, NaN taken as 0 m.
AtmosphereState us1976(double geometricAltitude);

} // namespace ascent::model
