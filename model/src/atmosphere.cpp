#include "ascent/model/atmosphere.hpp"

#include "ascent/model/units.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>

namespace ascent::model {

namespace {

constexpr double effectiveEarthRadius = 6'356'766.0; // r0 of the standard [m]
constexpr double sutherlandConstant = 1.458e-6;      // β [kg/(m·s·K^½)]
constexpr double sutherlandTemperature = 110.4;      // S [K]
constexpr double molecularWeightStart = 80'000.0;    // geometric altitude where M/M0 starts to fall [m]
constexpr double molecularWeightStep = 500.0;        // spacing of the standard's M/M0 table [m]

// M/M0 from 80 to 86 km geometric altitude in 0.5 km steps, the standard's Table 8.
constexpr std::array<double, 13> molecularWeightRatio{1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                                      0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                      0.999694, 0.999641, 0.999579};

struct Layer {
    double baseAltitude;    // geopotential H_b [m]
    double baseTemperature; // molecular-scale T_M,b [K]
    double lapseRate;       // dT_M/dH [K/m]
    double basePressure;    // p_b [Pa]
};

// Pressure at geopotential altitude H within a layer, hydrostatic equilibrium with g0 throughout.
double layerPressure(const Layer& layer, double altitude)
{
    const double rise = altitude - layer.baseAltitude;
    if (layer.lapseRate == 0.0)
        return layer.basePressure *
               std::exp(-standardGravity * rise / (airSpecificGasConstant * layer.baseTemperature));
    const double temperature = layer.baseTemperature + layer.lapseRate * rise;
    return layer.basePressure * std::pow(layer.baseTemperature / temperature,
                                         standardGravity / (airSpecificGasConstant * layer.lapseRate));
}

// The base pressures follow from 101 325 Pa by carrying each layer's pressure to the next base, as the
// standard does; computed once.
const std::array<Layer, 7>& layers()
{
    static const std::array<Layer, 7> table = [] {
        constexpr std::array<double, 7> base{0.0, 11'000.0, 20'000.0, 32'000.0, 47'000.0, 51'000.0, 71'000.0};
        constexpr std::array<double, 7> lapse{-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};
        std::array<Layer, 7> result{};
        result[0] = {base[0], 288.15, lapse[0], standardSeaLevelPressure};
        for (std::size_t i = 1; i < result.size(); ++i) {
            const Layer& below = result[i - 1];
            const double temperature =
                below.baseTemperature + below.lapseRate * (base[i] - below.baseAltitude);
            result[i] = {base[i], temperature, lapse[i], layerPressure(below, base[i])};
        }
        return result;
    }();
    return table;
}

double kineticToMolecularWeightRatio(double geometricAltitude)
{
    if (geometricAltitude <= molecularWeightStart)
        return 1.0;
    const double position = (geometricAltitude - molecularWeightStart) / molecularWeightStep;
    const std::size_t last = molecularWeightRatio.size() - 1;
    const auto index = static_cast<std::size_t>(position);
    if (index >= last)
        return molecularWeightRatio[last];
    const double fraction = position - static_cast<double>(index);
    return molecularWeightRatio[index] +
           fraction * (molecularWeightRatio[index + 1] - molecularWeightRatio[index]);
}

double sutherlandViscosity(double temperature)
{
    return sutherlandConstant * temperature * std::sqrt(temperature) / (temperature + sutherlandTemperature);
}

AtmosphereState stateWithin(double geometricAltitude)
{
    const double altitude = geopotentialAltitude(geometricAltitude);
    const auto& table = layers();
    std::size_t index = 0;
    while (index + 1 < table.size() && altitude >= table[index + 1].baseAltitude)
        ++index;
    const Layer& layer = table[index];

    const double molecularTemperature =
        layer.baseTemperature + layer.lapseRate * (altitude - layer.baseAltitude);
    AtmosphereState state;
    state.temperature = molecularTemperature * kineticToMolecularWeightRatio(geometricAltitude);
    state.pressure = layerPressure(layer, altitude);
    // ρ = p M0 / (R* T_M) and a = √(κ R* T / M) both hold with the molecular-scale temperature and M0.
    state.density = state.pressure / (airSpecificGasConstant * molecularTemperature);
    state.speedOfSound = std::sqrt(airHeatCapacityRatio * airSpecificGasConstant * molecularTemperature);
    state.dynamicViscosity = sutherlandViscosity(state.temperature);
    state.kinematicViscosity = state.dynamicViscosity / state.density;
    return state;
}

// The U.S. Standard Atmosphere 1976, Table 4 (geometric altitude): z [km], T [K], p [Pa], ρ [kg/m³].
// Adjacent rows obey hydrostatic equilibrium dp/dz = −ρ g to the accuracy of the interpolation
// (tests/model/tst_atmosphere.cpp checks it), which guards the copy against a wrong digit.
constexpr UpperAtmosphereRow upperTable[] = {
    {86e3, 186.87, 3.7338e-1, 6.958e-6},    {90e3, 186.87, 1.8359e-1, 3.416e-6},
    {95e3, 188.42, 7.5966e-2, 1.393e-6},    {100e3, 195.08, 3.2011e-2, 5.604e-7},
    {110e3, 240.00, 7.1042e-3, 9.708e-8},   {120e3, 360.00, 2.5382e-3, 2.222e-8},
    {130e3, 469.27, 1.2505e-3, 8.152e-9},   {140e3, 559.63, 7.2028e-4, 3.831e-9},
    {150e3, 634.39, 4.5422e-4, 2.076e-9},   {160e3, 696.29, 3.0395e-4, 1.233e-9},
    {180e3, 790.07, 1.5271e-4, 5.194e-10},  {200e3, 854.56, 8.4736e-5, 2.541e-10},
    {250e3, 941.33, 2.4767e-5, 6.073e-11},  {300e3, 976.01, 8.7704e-6, 1.916e-11},
    {400e3, 995.83, 1.4518e-6, 2.803e-12},  {500e3, 999.24, 3.0236e-7, 5.215e-13},
    {600e3, 999.85, 8.2130e-8, 1.137e-13},  {700e3, 999.97, 3.1908e-8, 3.070e-14},
    {800e3, 999.99, 1.7036e-8, 1.136e-14},  {900e3, 1000.0, 1.0873e-8, 5.759e-15},
    {1000e3, 1000.0, 7.5138e-9, 3.561e-15},
};
constexpr int upperRows = int(std::size(upperTable));

/// Between 86 and 1000 km: T linear, p and ρ log-linear between the table's rows; the first row is the
/// layers' own state at 86 km.
AtmosphereState stateAbove(double geometricAltitude)
{
    static const AtmosphereState base = stateWithin(us1976LayersTopAltitude);
    int k = 1;
    while (k + 1 < upperRows && geometricAltitude > upperTable[k].altitude)
        ++k;
    const UpperAtmosphereRow& hi = upperTable[k];
    const UpperAtmosphereRow lo =
        k == 1 ? UpperAtmosphereRow{us1976LayersTopAltitude, base.temperature, base.pressure, base.density}
               : upperTable[k - 1];
    const double f = (geometricAltitude - lo.altitude) / (hi.altitude - lo.altitude);
    AtmosphereState state;
    state.temperature = lo.temperature + f * (hi.temperature - lo.temperature);
    state.pressure = lo.pressure * std::pow(hi.pressure / lo.pressure, f);
    state.density = lo.density * std::pow(hi.density / lo.density, f);
    state.speedOfSound = std::sqrt(airHeatCapacityRatio * state.pressure / state.density);
    state.dynamicViscosity = sutherlandViscosity(state.temperature);
    state.kinematicViscosity = state.dynamicViscosity / state.density;
    return state;
}

} // namespace

const UpperAtmosphereRow* upperAtmosphereTable(int* count)
{
    if (count)
        *count = upperRows;
    return upperTable;
}

double geopotentialAltitude(double geometricAltitude)
{
    const double altitude = geometricAltitude > 0.0 ? geometricAltitude : 0.0;
    return effectiveEarthRadius * altitude / (effectiveEarthRadius + altitude);
}

AtmosphereState us1976(double geometricAltitude)
{
    if (!(geometricAltitude > 0.0))
        return stateWithin(0.0);
    if (geometricAltitude <= us1976LayersTopAltitude)
        return stateWithin(geometricAltitude);
    if (geometricAltitude <= us1976TopAltitude)
        return stateAbove(geometricAltitude);
    static const AtmosphereState top = stateAbove(us1976TopAltitude);
    AtmosphereState vacuum = top;
    vacuum.pressure = 0.0;
    vacuum.density = 0.0;
    vacuum.kinematicViscosity = 0.0;
    return vacuum;
}

} // namespace ascent::model
