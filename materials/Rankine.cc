#include "materials/Rankine.hh"

namespace compax {

template <int dim>
Rankine<dim>::Rankine(std::string name, double E, double nu, double density, double tensileStrength,
                      double fractureEnergy)
    : bulk_(std::move(name), E, nu, density), ft_(tensileStrength), Gf_(fractureEnergy)
{
}

template class Rankine<2>;
template class Rankine<3>;

}  // namespace compax
