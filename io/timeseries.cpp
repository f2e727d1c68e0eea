#include "io/timeseries.hpp"

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace sph::io {

Timeseries::Timeseries(std::filesystem::path file, double referenceTime_s, double referenceLength_m)
    : file_(std::move(file)), referenceTime_s_(referenceTime_s), referenceLength_m_(referenceLength_m) {}

const char* Timeseries::header() {
  return "time,T,width,width_over_length,height,max_pressure,max_wall_pressure,kinetic_energy,"
         "potential_energy,internal_energy,min_density,max_density,max_speed,momentum_x,momentum_y,"
         "fluid_particles,dt,max_density_deviation,inside_walls,min_pair_distance_over_dx";
}

void Timeseries::add(double time_s, double dt_s, const FluidStats& s) {
  rows_.push_back(fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                              "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g},{:.6g},{},{:.6g}",
                              time_s, time_s / referenceTime_s_, s.width_m, s.width_m / referenceLength_m_,
                              s.height_m, s.maxPressure_Pa, s.maxWallPressure_Pa, s.kineticEnergy_J,
                              s.potentialEnergy_J, s.internalEnergy_J, s.minDensity, s.maxDensity,
                              s.maxSpeed_ms, s.momentum[0], s.momentum[1], s.fluidParticles, dt_s,
                              s.maxDensityDeviation, s.insideWalls, s.minPairDistanceOverDx));
}

void Timeseries::write() const {
  std::string text = header();
  text += '\n';
  for (const auto& r : rows_) {
    text += r;
    text += '\n';
  }
  writeFileAtomically(file_, text);
}

}  // namespace sph::io
