# compax materials table (the paper's Tables 1 and 2, plus verification materials).
# Units: N, mm, s; E and stresses in MPa (N/mm^2); density in t/mm^3 (tonne per cubic millimetre).
# Table 1 prints the ductile densities as 7.9e-3 "kg/mm^3": a unit slip, steel is 7.9e-9 t/mm^3;
# the brittle 2.0e-6 kg/mm^3 is 2.0e-9 t/mm^3.
# Scenes and the command line override any entry (e.g. -mat_soft_ductile_yield_stress 60).

# Table 1, soft ductile particle
mat_soft_ductile_model: von_mises
mat_soft_ductile_E: 1.96e5
mat_soft_ductile_nu: 0.33
mat_soft_ductile_density: 7.9e-9
mat_soft_ductile_yield_stress: 50.0
mat_soft_ductile_hardening_modulus: 500.0

# Table 1, hard ductile particle
mat_hard_ductile_model: von_mises
mat_hard_ductile_E: 2.0e5
mat_hard_ductile_nu: 0.3
mat_hard_ductile_density: 7.9e-9
mat_hard_ductile_yield_stress: 240.0
mat_hard_ductile_hardening_modulus: 500.0

# Table 2, iron powder (triaxial emulation)
mat_iron_powder_model: von_mises
mat_iron_powder_E: 1.96e5
mat_iron_powder_nu: 0.33
mat_iron_powder_density: 7.9e-9
mat_iron_powder_yield_stress: 50.0
mat_iron_powder_hardening_modulus: 500.0

# Elastic steel for the Hertz verification scenes
mat_steel_elastic_model: elastic
mat_steel_elastic_E: 2.0e5
mat_steel_elastic_nu: 0.3
mat_steel_elastic_density: 7.9e-9

# Table 1, brittle particle (nu is not in the table: 0.2, a typical ceramic value). The tensile
# strength and fracture energy are as printed; with E they give a characteristic length
# E G_f / f_t^2 = 25 m, so a 0.5 mm particle of this material behaves as a ductile one in tension
# (docs/fracture.md).
mat_brittle_model: rankine
mat_brittle_E: 5.0e5
mat_brittle_nu: 0.2
mat_brittle_density: 2.0e-9
mat_brittle_tensile_strength: 0.2
mat_brittle_fracture_energy: 0.002
