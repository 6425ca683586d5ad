#pragma once
// Measured RSSI surveys: the survey CSV format (see /work/shared/data/surveys/README.md), repeated
// samples at one spot averaged, and the scattered spots turned into a regular-grid field.
//
// Format: lines starting with '#' are comments (blank lines are skipped too); the first other line
// is the header naming the columns x_mm, y_mm, rssi_dbm (any order, extra columns ignored); every
// following line is one measurement with as many columns as the header.
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "swarm/field/field.hpp"

namespace swarm::field {

/// The rows of a survey file as read, in file order.
struct SurveySamples {
  std::vector<Eigen::Vector2d> positions_mm;
  std::vector<double> rssi_dbm;
  std::string source;  ///< the file it came from (names it in errors and describe())
};

/// Reads a survey CSV. Every problem is an InputError naming the file and, for a row, the line:
/// "flat.csv:17: rssi_dbm: not a number (got \"abc\")". Also rejected: a missing file, a missing
/// header column, a row with too few or too many columns, NaN/inf values, fewer than 3 distinct
/// positions, and positions that all lie on one horizontal or vertical line (empty area).
SurveySamples read_survey_csv(const std::filesystem::path& file);

/// One entry per distinct position: the mean of all samples taken exactly there.
struct SurveySpots {
  std::vector<Eigen::Vector2d> positions_mm;
  std::vector<double> mean_rssi_dbm;
  std::vector<int> sample_count;
  std::size_t size() const { return positions_mm.size(); }
};
/// Groups samples with identical coordinates and averages their RSSI (in dB, as the files hold).
/// Spots come out sorted by (x, y).
SurveySpots average_repeats(const SurveySamples& samples);

/// The within-spot noise of a survey's readings (see ReadingNoise); sd_db is 0 and spots 0 when no
/// position was measured twice.
ReadingNoise reading_noise_of(const SurveySamples& samples);

/// How scattered spots fill the regular grid.
enum class Interpolation {
  /// Nadaraya-Watson Gaussian-kernel smoothing over the k nearest spots (default, see
  /// docs/field.md):
  /// a weighted local mean, so the several-dB noise between neighbouring spots is averaged out
  /// instead of being reproduced as spurious peaks.
  kGaussianKernel,
  /// Inverse-distance weighting over the k nearest spots, weight 1/d^power (exact at the spots).
  kIdw,
  /// Value of the nearest spot (Voronoi cells); the baseline the others must beat.
  kNearest,
};

struct SurveyOptions {
  double grid_step_mm = 50.0;  ///< spacing of the precomputed grid
  Interpolation method = Interpolation::kGaussianKernel;
  int neighbours = 16;             ///< k for the kernel and IDW
  double kernel_sigma_mm = 150.0;  ///< Gaussian kernel width
  double idw_power = 2.0;
  /// A file whose spots already form a complete regular grid (what write_grid_csv() produces) is
  /// used as the grid itself, so reading a grid CSV back gives exactly its values at the nodes.
  bool use_regular_grid_as_is = true;
};

/// Estimates the field at any point from the spots by the chosen method. Construction builds a
/// spatial index; estimate() is const and thread-safe.
class SpotInterpolator {
 public:
  SpotInterpolator(SurveySpots spots, SurveyOptions options);
  ~SpotInterpolator();
  SpotInterpolator(SpotInterpolator&&) noexcept;
  SpotInterpolator& operator=(SpotInterpolator&&) noexcept;

  /// Estimate at p, ignoring every spot closer than exclusion_radius_mm to `excluded_centre`
  /// (leave-one-out and leave-a-disc-out cross-validation); exclusion_radius_mm < 0: none ignored.
  double estimate(const Eigen::Vector2d& p, const Eigen::Vector2d& excluded_centre = {},
                  double exclusion_radius_mm = -1.0) const;
  const SurveySpots& spots() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct InterpolationError {
  double rmse_db = 0.0;
  double mae_db = 0.0;
  std::size_t spots = 0;  ///< spots that were predicted
};
/// Cross-validation error over the spots: each spot is predicted from the others (its own samples
/// left out, and with exclusion_radius_mm > 0 every spot within that distance as well, which
/// measures interpolation *between* survey points rather than along the robot's dense track).
InterpolationError leave_one_out_error(const SurveySpots& spots, const SurveyOptions& options,
                                       double exclusion_radius_mm = 0.0);

/// A regular-grid field over the samples' bounding box, filled from the averaged spots; it carries
/// the samples' reading_noise_of().
FieldPtr survey_field(const SurveySamples& samples, const SurveyOptions& options = {});
/// read_survey_csv() + survey_field().
FieldPtr load_survey(const std::filesystem::path& file, const SurveyOptions& options = {});

}  // namespace swarm::field
