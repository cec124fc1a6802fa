#include "ascent/model/atmosphere.hpp"

#include "ascent/model/units.hpp"

#include <array>
#include <cmath>
#include <cstddef>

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

} // namespace

double geopotentialAltitude(double geometricAltitude)
{
    const double altitude = geometricAltitude > 0.0 ? geometricAltitude : 0.0;
    return effectiveEarthRadius * altitude / (effectiveEarthRadius + altitude);
}

AtmosphereState us1976(double geometricAltitude)
{
    if (!(geometricAltitude > 0.0))
        return stateWithin(0.0);
    if (geometricAltitude <= us1976TopAltitude)
        return stateWithin(geometricAltitude);
    static const AtmosphereState top = stateWithin(us1976TopAltitude);
    AtmosphereState vacuum = top;
    vacuum.pressure = 0.0;
    vacuum.density = 0.0;
    vacuum.kinematicViscosity = 0.0;
    return vacuum;
}

} // namespace ascent::model
