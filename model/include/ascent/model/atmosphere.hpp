#pragma once
// The U.S. Standard Atmosphere 1976 from sea level to 1000 km: the air the aerodynamic forces (4.26–4.29),
// the Mach number (4.30), the Reynolds number (4.31) and the altitude thrust (4.22–4.25) need.

namespace ascent::model {

/// Ratio of specific heats of air κ [1], used for the speed of sound and in (4.33).
inline constexpr double airHeatCapacityRatio = 1.4;
/// Specific gas constant of sea-level air R = R* / M0 = 8314.32 / 28.9644 [J/(kg·K)], as the standard uses.
inline constexpr double airSpecificGasConstant = 8314.32 / 28.9644;
/// Sea-level pressure of the standard, the book's p0 in (4.22–4.25) [Pa].
inline constexpr double standardSeaLevelPressure = 101325.0;
/// The top of the standard's layers of linear temperature: 86 km geometric altitude (84.852 km
/// geopotential) [m]. Above it the standard gives tables, not layers.
inline constexpr double us1976LayersTopAltitude = 86000.0;
/// The top of the modelled atmosphere: 1000 km geometric altitude, the standard's last table row [m].
inline constexpr double us1976TopAltitude = 1'000'000.0;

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
/// 86 to 1000 km: the standard's tabulated kinetic temperature, pressure and density (its Table 4, at the
/// rows of upperAtmosphereTable()), the temperature interpolated linearly and the pressure and density
/// log-linearly, starting from the layers' own values at 86 km so that nothing jumps there. The mean
/// molecular weight falls above 86 km, so the speed of sound is √(κ p/ρ) there (= √(κ R* T/M)); the
/// dynamic viscosity is Sutherland's of the kinetic temperature (the standard gives neither above 86 km).
/// Below 0 m the state is that of 0 m. Above 1000 km the model has no gas: pressure and density are 0, the
/// temperature, speed of sound and dynamic viscosity keep their 1000 km values, and the kinematic viscosity
/// is reported as 0 rather than infinite. Every member is finite for every input, NaN taken as 0 m.
AtmosphereState us1976(double geometricAltitude);

/// One row of the standard's table above 86 km.
struct UpperAtmosphereRow {
    double altitude;    ///< geometric z [m]
    double temperature; ///< T [K]
    double pressure;    ///< p [Pa]
    double density;     ///< ρ [kg/m³]
};
/// The rows us1976 interpolates above 86 km, from 86 km (the standard's rounded values; us1976 starts from
/// the layers' own there) to 1000 km.
const UpperAtmosphereRow* upperAtmosphereTable(int* count);

} // namespace ascent::model
