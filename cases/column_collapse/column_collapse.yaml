# Granular column collapse (REFERENCES.md section 3; Bui et al. 2008 aluminium-rod test):
# a dry cohesionless column L0 = 0.2 m long, H0 = 0.1 m high (aspect ratio a = H0 / L0 = 0.5)
# against a free-slip wall at x = 0, released at t = 0 on a no-slip base. Drucker-Prager matched
# to Mohr-Coulomb, c = 0, phi = 19.8 deg, psi = 0, E = 0.84 MPa, nu = 0.3, rho = 2650 kg/m^3.
# Scored on: the plateau kept at H0, the failure line near 45 + phi / 2 = 54.9 deg, and the
# run-out D = (L_inf - L0) / L0 against the quasi-2D scaling laws (Lube et al. 2005: 1.2 a;
# Lajeunesse et al. 2005: 1.8 a). Other aspect ratios: --set phases.soil.blocks.0.max=[0.2,0.2] (a = 1).
name: column_collapse
dimension: 2
description: granular column collapse, a = 0.5, Bui et al. 2008
particles:
  dx: 0.002
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 1.0
  # Symplectic: its energy balance closes within 2 % at CFL 0.3 (Verlet's misses by 7.6 % at 0.2;
  # docs/VALIDATION.md, "Energy record").
  scheme: symplectic
  cfl: 0.3
domain:
  min: [-0.05, -0.05]
  max: [1.3, 0.6]
output:
  frame_interval: 0.05
  probe_interval: 0.005
phases:
  - name: soil
    model: soil
    density: 2650
    law: {model: drucker_prager, young_modulus: 0.84e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 19.8,
          dilatancy_angle: 0}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    # After every step the flowing soil's stress is its neighbours' linear fit: without it the noise
    # of the velocity divergence cuts 14 % of the flowing soil to zero stress and the volume grows
    # 2 % (docs/VALIDATION.md, "Stress regularisation").
    stress_regularisation: 1
    initial_stress: {model: k0}
    blocks:
      - {min: [0, 0], max: [0.2, 0.1]}
walls:
  # 0.01 m thick: at least the kernel support 2h at dx <= 0.0038.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-0.01, -0.01], max: [1.2, 0.0], normal: [0, 1]}}
  - {name: back, holds: [soil], slip: free_slip, block: {min: [-0.01, 0.0], max: [0.0, 0.5], normal: [1, 0]}}
probes:
  - {name: runout, model: furthest_particle, layer: soil, axis: x, origin: 0}
  # The deposit's run-out (REFERENCES 3): the front of the rearmost 99 % of the mass, and the end
  # of the part at least 3 particles thick.
  - {name: runout_mass, model: mass_front, layer: soil, axis: x, origin: 0, fraction: 0.99}
  - {name: runout_deposit, model: deposit_front, layer: soil, axis: x, origin: 0, min_particles: 3}
  # The deposit's surface angle over the middle third of its extent (issue 11: against phi).
  - {name: surface_slope, model: surface_slope, layer: soil, axis: x, origin: 0}
  - {name: plateau, model: surface_height, layer: soil, at: [0.01], band: 0.02}
  - {name: failure_angle, model: failure_line_angle, layer: soil, from: 0.02, to: 0.08}
  - {name: max_displacement, model: displacement, layer: soil}
  - {name: max_plastic_strain, model: field_maximum, layer: soil, field: plastic_strain}
  # Spurious dilation (issue 11): with psi = 0 the soil should keep its volume, and the moved
  # soil inside the flow should not be tension-cracked to zero stress.
  - {name: volume, model: volume, layer: soil}
  - {name: stress_free_fraction, model: stress_free_fraction, layer: soil}
  # The soil's energy record (J per metre of depth): what the potential-energy drop became.
  - {name: energy_potential_drop, model: energy, layer: soil, term: potential_drop}
  - {name: energy_kinetic, model: energy, layer: soil, term: kinetic}
  - {name: energy_elastic, model: energy, layer: soil, term: elastic}
  - {name: energy_plastic, model: energy, layer: soil, term: plastic}
  - {name: energy_viscous, model: energy, layer: soil, term: viscous}
  - {name: energy_wall, model: energy, layer: soil, term: wall}
  - {name: energy_residual, model: energy, layer: soil, term: residual}
results:
  - {name: relative_runout, model: relative_change, probe: runout}
  - {name: relative_runout_mass, model: relative_change, probe: runout_mass}
  - {name: relative_runout_deposit, model: relative_change, probe: runout_deposit}
  - {name: volume_change, model: relative_change, probe: volume}
  - {name: energy_residual_fraction, model: ratio, of: [energy_residual, energy_potential_drop]}
