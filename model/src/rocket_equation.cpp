#include "ascent/model/rocket_equation.hpp"

#include <cmath>
#include <cstddef>

namespace ascent::model {

double idealVelocity(double isp, double launchMass, double burnoutMass)
{
    return isp * std::log(launchMass / burnoutMass);
}

double idealVelocity(std::span<const double> isp, std::span<const double> massRatio)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < isp.size() && i < massRatio.size(); ++i)
        sum += isp[i] * std::log(massRatio[i]);
    return sum;
}

double massRatioFromRatios(double payloadRatio, double structuralRatio)
{
    return (1.0 + payloadRatio) / (structuralRatio + payloadRatio);
}

double finalVelocityPerIsp(double payloadRatio, double structuralRatio)
{
    return std::log(massRatioFromRatios(payloadRatio, structuralRatio));
}

} // namespace ascent::model
