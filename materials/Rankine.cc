#include "materials/Rankine.hh"

namespace compax {

template <int dim>
Rankine<dim>::Rankine(std::string name, double E, double nu, double density, double tensileStrength,
                      double fractureEnergy)
    : bulk_(std::move(name), E, nu, density), ft_(tensileStrength), Gf_(fractureEnergy)
{
}

// Representative values: Table 1's brittle particle (inputs/materials.yaml).
template <int dim>
ModelSpec<dim> Rankine<dim>::spec()
{
  std::vector<ParameterSpec> parameters = elasticConstantSpecs(5e5, 0.2, 2e-9);
  parameters.push_back({"tensile_strength", "Tensile strength f_t of the cohesive links (MPa) [rankine, required]",
                        Bound::Positive, 0.2});
  parameters.push_back({"fracture_energy",
                        "Fracture energy G_f, dissipated per unit crack area (N mm/mm^2) [rankine, required]",
                        Bound::Positive, 0.002});
  return {"rankine", parameters,
          [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
            return std::make_unique<Rankine<dim>>(name, p["E"], p["nu"], p["density"], p["tensile_strength"],
                                                  p["fracture_energy"]);
          }};
}

template class Rankine<2>;
template class Rankine<3>;

}  // namespace compax
