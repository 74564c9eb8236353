// The walking-gait genome: the ten parameters of Table I of Pérez, Rivas and Cañas,
// "Evolutionary learning of walking gaits for Nao humanoid robot using the Gazebo simulator",
// and the four gains of the feedback model (controller.h), which go beyond the paper.
//
// Two gait models share this genome. The paper's open-loop CPG ("cpg", the default) is the
// ten Table I genes with every feedback gain 0; "cpg-feedback" also searches the gains. A
// genome whose gains are all 0 is the open-loop CPG, bit for bit: its JSON form has the ten
// Table I keys only, as it always had.
//
// Units are in the names: degrees for amplitudes and offsets, radians for phases, hertz for the
// common frequency, and a percentage (0-100) for the swing amplitude. How the genes become joint
// angles is in cpg.h and docs/concepts/gait-model.md.
#pragma once

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string_view>

#include "evogait/common/fields.h"

namespace evogait::gait {

inline constexpr std::size_t kTableIGeneCount = 10;  // the paper's genes, first
inline constexpr std::size_t kGeneCount = 14;        // and the feedback model's gains

// The gait models, by name (docs/concepts/gait-model.md).
enum class GaitModel {
  kCpg,          // the paper's open-loop CPG: the feedback gains held at 0
  kCpgFeedback,  // the CPG with the gyro and heading feedback of controller.h
};
inline constexpr fields::Choices<GaitModel, 2> kGaitModels{{{GaitModel::kCpg, "cpg"}, {GaitModel::kCpgFeedback, "cpg-feedback"}}};

// Genes in Table I order. Values are full double precision: trials are chaotic, and a genome
// rounded to six digits is a different gait.
struct Genome {
  double frequency_hz = 1.0;
  double hip_pitch_amplitude_deg = 0.0;
  double hip_pitch_offset_deg = -20.0;
  double knee_pitch_amplitude_deg = 0.0;
  double knee_pitch_phase_rad = 0.0;
  double knee_pitch_offset_deg = 40.0;
  double ankle_pitch_amplitude_deg = 0.0;
  double ankle_pitch_phase_rad = 0.0;
  double ankle_pitch_offset_deg = -20.0;
  double swing_amplitude = 0.0;
  // The feedback model's gains (controller.h); 0 in the open-loop CPG.
  double ankle_pitch_gyro_gain_s = 0.0;
  double ankle_roll_gyro_gain_s = 0.0;
  double hip_roll_gyro_gain_s = 0.0;
  double heading_gain_per_rad = 0.0;

  bool operator==(const Genome&) const = default;
};

// The range and discretisation of one gene.
struct GeneSpec {
  std::string_view key;  // JSON key, e.g. "hip_pitch_amplitude_deg"
  double min;
  double max;
  int levels;     // number of discrete values of the paper's grid
  // A phase: the gait is the same at v and v + 2π. The genome accepts [min, max] (the knee's
  // Table I range spans two periods), but the search and the grid span one period centred in
  // it, [mid - π, mid + π), so that no two grid levels are the same angle.
  bool periodic;
  bool feedback;  // a gain of the feedback model (0 in the open-loop CPG), not a Table I gene
  std::string_view meaning;     // one sentence, with the unit
  double Genome::* field;       // the gene in the struct
  // The searched span: [min, max], or one period [mid - π, mid + π) for a phase.
  double SearchMin() const;
  double SearchMax() const;
  // The k-th grid value, k in [0, levels). Non-periodic genes include both ends:
  // min + k (max - min) / (levels - 1); periodic genes span one period:
  // SearchMin() + k 2π / levels.
  double Level(int k) const;
  // Index of the grid value nearest to v (v is clamped to [min, max] first; a phase is wrapped
  // into its period).
  int NearestLevel(double v) const;
};

// Table I, in Genome field order, then the feedback gains. The frequency is free in the paper;
// our range is 0.1-2.5 Hz in 0.1 Hz steps (their grid used steps of 0.1 Hz).
const std::array<GeneSpec, kGeneCount>& GeneSpecs();

// The gene named `key`, or nullptr.
const GeneSpec* FindGene(std::string_view key);

std::array<double, kGeneCount> ToVector(const Genome& g);
Genome FromVector(const std::array<double, kGeneCount>& v);

// Throws Error(kInvalidArgument) naming the first gene that is not finite or out of range.
void Validate(const Genome& g);

// Whether any feedback gain is not 0 (the genome needs the feedback model's sensors).
bool ClosedLoop(const Genome& g);

// Strict JSON form: an object with the ten Table I keys (all required, numbers only) and the
// four feedback gains (optional, 0 when left out); no other key. FromJson validates; ToJson
// writes full double precision, and the gains only when one is not 0.
Genome GenomeFromJson(const nlohmann::json& j, std::string_view path = "");
nlohmann::json ToJson(const Genome& g);
// The JSON Schema of that form: every gene with its range and meaning (the API's Genome).
nlohmann::json GenomeSchema();

// Snaps every gene to its nearest grid level.
Genome SnapToLevels(const Genome& g);

// log2 of the number of grid points of the nine Table I genes other than the frequency (the paper's
// "2^51 possible walking gaits" fixes the frequency).
double Log2GridSizeWithoutFrequency();

}  // namespace evogait::gait
