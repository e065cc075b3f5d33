#pragma once
/// \file
/// Frank close-fit source method for a ship cross-section in deep water.
///
/// Radiation (sway 2, heave 3, roll 4), diffraction and Froude-Krylov excitation for any wave
/// heading, infinite-frequency added mass, far-field wave amplitudes and free-surface elevations.
/// Irregular frequencies are removed by an interior-waterline lid (extended boundary condition,
/// Ohmatsu 1975): source panels on the interior waterplane z = 0 with phi = 0 imposed there.
/// Symmetric half-sections are solved as one symmetric and one antisymmetric problem of half the
/// size (method of images in y = 0).
///
/// Public results follow seastrip's conventions (docs/conventions.md): time factor e^{+i omega t},
/// wave crest at the origin at t = 0, roll positive starboard-down (rotation about +x, from +y
/// towards +z), moments about `SolverOptions::reference_point`. All quantities per unit length.
/// Indices 0, 1, 2 of vectors and matrices are the modes sway (2), heave (3), roll (4).

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "seastrip/bem2d/finite_depth_green_function.hpp"
#include "seastrip/core/constants.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::bem2d {

namespace detail {
class HullPressureExtrapolation;  ///< src/bem2d/hull_pressure.hpp
}  // namespace detail

/// Index of each mode in the 3-vectors and 3x3 matrices.
enum Mode : int { sway = 0, heave = 1, roll = 2 };

using Matrix3 = Eigen::Matrix3d;
using ComplexVector3 = Eigen::Vector3cd;

/// Options of the section solver; `validate()` reports every invalid value at once.
struct SolverOptions {
  geometry::PanellingOptions panelling{};
  /// Remove irregular frequencies with the interior-waterline lid (default on).
  bool remove_irregular_frequencies = true;
  /// Lid panels on the stored contour's waterline (half for symmetric sections); 0 = automatic,
  /// sized as twice the mean hull panel.
  int lid_panel_count = 0;
  double water_density = default_water_density;  ///< rho [kg/m^3]
  double gravity = default_gravity;              ///< g [m/s^2]
  /// Water depth h [m] over a flat rigid bottom; infinite (the default) is deep water. Must exceed
  /// the section's draught. Finite depth uses bem2d/finite_depth_green_function.hpp and the
  /// incident wave cosh k(z + h) / cosh(kh) with omega^2 = g k tanh(kh).
  double water_depth = waves::deep_water;
  /// Reference point (y, z) [m] for roll and for moments; default the centreline at the waterline.
  Point2 reference_point{0.0, 0.0};
  /// Richardson extrapolation in the panel size (default on): every result is 2 R(N) - R(N/2),
  /// from the mesh of N panels and the mesh of N/2 of which it is an exact refinement. The
  /// flat-panel method's error is proportional to 1/N, so this removes the leading error term
  /// for about 1.25 times the cost of the fine mesh alone. N is rounded up to an even number.
  bool richardson_extrapolation = true;

  /// Throws InputError listing every invalid option (`source` names where they came from).
  void validate(const std::string& source = "solver options") const;
};

/// Exciting force for one wave heading, per unit wave amplitude and unit length
/// (N/m per m for sway and heave, N m/m per m for roll).
struct WaveExcitation {
  double heading_deg = 90.0;
  ComplexVector3 froude_krylov = ComplexVector3::Zero();
  ComplexVector3 diffraction = ComplexVector3::Zero();          ///< by direct diffraction
  ComplexVector3 diffraction_haskind = ComplexVector3::Zero();  ///< by the Haskind relation
  ComplexVector3 total = ComplexVector3::Zero();                ///< froude_krylov + diffraction
  ComplexVector3 total_haskind = ComplexVector3::Zero();
  /// Diffracted-wave elevation per unit incident amplitude at the requested free-surface points.
  std::vector<std::complex<double>> diffracted_elevation;
  /// Far-field amplitude of the scattered (diffracted) wave per unit incident amplitude on the
  /// port (y -> +inf) and starboard (y -> -inf) side: elevation ~ A e^{i(omega t - K|y|)}, the
  /// incident wave's crest at the origin at t = 0 (the reflected and transmitted waves of a fixed
  /// section in beam seas, bem2d/drift.hpp). Zero speed (incident k0 = K) only; zero when the
  /// request's `far_fields` is off.
  std::complex<double> scattered_far_field_port = 0.0, scattered_far_field_starboard = 0.0;
  /// Mean (second-order) force (F_y, F_z) on the fixed section per unit length and squared
  /// incident amplitude [N/m per m^2] (FrequencyRequest::near_field_drift), by direct pressure integration (Pinkster 1980 near field:
  /// the quadratic velocity term over the mean wetted contour and the waterline term of the
  /// relative elevation; docs/theory/bem2d.md). Zero speed only.
  Eigen::Vector2d mean_drift_fixed = Eigen::Vector2d::Zero();
};

/// First-order hull pressures at the midpoints of the full contour's hull panels
/// (SectionSolver::full_hull_panels() order), e^{+i omega t}, phase reference as the forces
/// (FrequencyRequest::hull_pressures). The force on the section is -int p n ds with n the
/// generalised normal into the fluid: the radiation pressures integrate to
/// (omega^2 a - i omega b) per unit motion, the incident ones to the Froude-Krylov force and the
/// diffraction ones to the direct diffraction force. Hydrodynamic pressure only: the hydrostatic
/// change of a moving panel, -rho g (heave + y roll), is the caller's (it depends on the
/// motions). With Richardson extrapolation each radiation and diffraction value is
/// 2 p(N) - p(N/2), the coarse mesh's pressures interpolated linearly in arc length to the fine
/// panel's midpoint within its smooth run of panels (docs/theory/bem2d.md, "Hull pressures");
/// the incident pressure is exact.
struct HullPressures {
  /// Radiation pressure per unit motion amplitude of each mode (column: sway, heave [Pa/m],
  /// roll [Pa/rad] about SolverOptions::reference_point): -rho d(phi)/dt of the forced motion.
  Eigen::MatrixX3cd radiation;
  /// Per requested heading: the incident wave's pressure (Froude-Krylov) and the diffracted
  /// wave's, per unit incident amplitude [Pa/m].
  std::vector<Eigen::VectorXcd> incident, diffraction;
  [[nodiscard]] bool empty() const noexcept { return radiation.rows() == 0; }
};

/// Result at one wave frequency.
struct FrequencyResult {
  double omega = 0.0;        ///< wave frequency [rad/s]
  double wave_number = 0.0;  ///< deep-water wave number K = omega^2/g [rad/m]
  /// Wave number k0 of the radiated and scattered waves [rad/m]: k0 tanh(k0 h) = K in depth h,
  /// K in deep water. The far-field amplitudes below are of waves e^{i(omega t - k0 |y|)}.
  double propagating_wave_number = 0.0;
  double water_depth = waves::deep_water;  ///< h [m] of the solve (SolverOptions::water_depth)
  Matrix3 added_mass = Matrix3::Zero();  ///< a_kj [kg/m, kg m/m, kg m^2/m]
  Matrix3 damping = Matrix3::Zero();     ///< b_kj [kg/(m s), ...]
  /// Radiated far-field wave amplitude per unit motion amplitude (A-bar) on the port side
  /// (y -> +inf) and starboard side (y -> -inf): elevation ~ A e^{i(omega t - K|y|)}. Zero
  /// when the request's `far_fields` is off.
  ComplexVector3 far_field_port = ComplexVector3::Zero();
  ComplexVector3 far_field_starboard = ComplexVector3::Zero();
  /// Radiated-wave elevation per unit motion amplitude, one row per requested point, column = mode.
  Eigen::MatrixX3cd radiated_elevation;
  std::vector<WaveExcitation> excitation;  ///< one per requested heading
  /// Per hull panel (FrequencyRequest::hull_pressures; empty otherwise).
  HullPressures hull_pressures;
  std::vector<std::string> warnings;       ///< physics warnings (panel size vs wavelength, ...)
};

/// What to compute at one frequency.
struct FrequencyRequest {
  double omega = 1.0;                        ///< wave frequency [rad/s], > 0
  std::vector<double> headings_deg{90.0};    ///< wave headings relative to the section [deg]
  /// y [m] of free-surface points (z = 0) outside the body for the elevation outputs.
  std::vector<double> elevation_points_y;
  /// Incident wave number k0 [rad/m] of each heading, for a section of a ship with forward speed
  /// (strip theory): the radiation and diffraction potentials oscillate at the encounter
  /// frequency `omega`, while the incident wave keeps k0 (its pressure is rho g e^{k0 z}, in
  /// finite depth rho g cosh k0(z + h) / cosh(k0 h); its normal velocity drives the diffraction).
  /// Empty: the wave number of `omega` (omega^2 / g in deep water) for every heading.
  std::vector<double> incident_wave_numbers;
  /// Compute WaveExcitation::mean_drift_fixed (the near-field pressure integration; off by
  /// default: strip theory's many headings per frequency do not need it).
  bool near_field_drift = false;
  /// Compute FrequencyResult::hull_pressures (off by default: the forces do not need them).
  bool hull_pressures = false;
  /// Compute the radiated and scattered far-field amplitudes (FrequencyResult::far_field_port
  /// and _starboard, WaveExcitation::scattered_far_field_*; on by default). Off, they are zero
  /// and the solve skips their panel integrals and, on the adjoint path, two transposed solves
  /// per block: the strip's stations and the radiation memory need neither.
  bool far_fields = true;
};

/// Solves the 2D radiation-diffraction problem of one section. Construction panels the section
/// and precomputes the frequency-independent (Rankine) influence matrices; `solve` is const and
/// thread-safe, so frequencies can be solved in parallel.
class SectionSolver {
 public:
  explicit SectionSolver(const geometry::Section& section, const SolverOptions& options = {});

  /// Infinite-frequency added mass, computed directly with phi = 0 on z = 0 (G = ln r1 - ln r2).
  [[nodiscard]] Matrix3 infinite_frequency_added_mass() const;

  /// Radiation, diffraction and excitation at one frequency. Throws NumericalError if the
  /// system is singular (names the frequency).
  [[nodiscard]] FrequencyResult solve(const FrequencyRequest& request) const;
  /// The same into `result`, reusing its storage: a loop over frequencies that keeps one result
  /// (one per thread) allocates nothing once each thread has solved a request of the shape
  /// (heading and point counts, outputs asked) on a solver of these panel counts and seen the
  /// request's incident waves (bem2d's scratch is per thread and only grows), for every output
  /// and in finite depth too (the bottom's terms and the near-field drift have their scratch
  /// there). After an exception `result` holds no meaningful values.
  void solve(const FrequencyRequest& request, FrequencyResult& result) const;

  /// Solves many frequencies in parallel (OpenMP). `progress(done, total)` is called after each.
  /// `near_field_drift` as in FrequencyRequest.
  [[nodiscard]] std::vector<FrequencyResult> solve_all(
      const std::vector<double>& omegas, const std::vector<double>& headings_deg,
      const std::vector<double>& elevation_points_y = {},
      const std::function<void(std::size_t, std::size_t)>& progress = {}, bool near_field_drift = false) const;

  /// First `count` irregular frequencies [rad/s] of the section without the lid, estimated from
  /// the rectangle of the same waterline beam B and draft T: K_n = (n pi/B) coth(n pi T/B)
  /// (John 1950; exact for a rectangle).
  [[nodiscard]] std::vector<double> estimated_irregular_frequencies(int count = 3) const;

  /// The highest frequency [rad/s] whose deep-water wavelength spans limits::panels_per_wavelength
  /// of the longest hull panel (of the coarse mesh with Richardson extrapolation): above it the
  /// solution goes to noise and then NaN, so callers refuse such frequencies.
  [[nodiscard]] double highest_resolved_frequency() const;

  [[nodiscard]] const std::vector<geometry::Panel>& hull_panels() const noexcept { return hull_; }
  [[nodiscard]] const std::vector<geometry::Panel>& lid_panels() const noexcept { return lid_; }
  /// Hull panels of the full contour (mirrored for symmetric sections).
  [[nodiscard]] const std::vector<geometry::Panel>& full_hull_panels() const noexcept {
    return full_hull_;
  }
  [[nodiscard]] const SolverOptions& options() const noexcept { return options_; }
  [[nodiscard]] const geometry::SectionProperties& section_properties() const noexcept {
    return properties_;
  }
  [[nodiscard]] bool symmetric() const noexcept { return symmetric_; }
  /// Appends to `key` the bytes of everything the solver's results depend on besides the request
  /// (the options and the panels), for the caches of sections' and ships' data.
  void append_identity(std::string& key) const;
  /// The N/2-panel solver used for Richardson extrapolation (null when it is off).
  [[nodiscard]] const SectionSolver* coarse_mesh_solver() const noexcept { return coarse_.get(); }

 private:
  struct ParityBlock {
    int parity = 0;                  ///< +1 symmetric, -1 antisymmetric, 0 no symmetry used
    Eigen::MatrixXd rankine_potential;   ///< (hull+lid) x (hull+lid)
    Eigen::MatrixXd rankine_derivative;  ///< hull x (hull+lid), principal value
    /// hull x 3: for stored hull panel i, the sum over its full-contour panels k (itself and its
    /// mirror image, the image times the parity) of n_mode(k) l_k. The block's hull potentials
    /// phi give int phi n_mode ds = force_weights^T phi.
    Eigen::MatrixX3d force_weights;
  };
  struct FullContourIndex {
    int half_index = 0;
    bool mirrored = false;
  };

  struct Workspace;  ///< per-thread scratch matrices of one solve (section_solver.cpp)
  struct PointGeometry;  ///< the frequency-free part of free-surface points' influence (section_solver.cpp)
  /// The incident wave's depth profile times its phase, Z(z) e^{i k y sin(beta)}, on every
  /// full-contour hull panel: at its midpoint (Z, and the vertical velocity's profile Z_s) and at
  /// its three Gauss points (q = 0, 1, 2 from the panel's start).
  struct IncidentSamples {
    std::vector<std::complex<double>> midpoint;
    std::vector<std::complex<double>> midpoint_sinh;
    std::vector<std::array<std::complex<double>, 3>> gauss;
    std::vector<std::complex<double>> normal_velocity;  ///< d(phi_I)/dn at each full-contour hull panel's midpoint
    /// Froude-Krylov force (sway, heave, roll about the origin; internal e^{-i omega t}) of the
    /// wave: -integral p_I n ds with p_I = rho g Z e^{i k y sin(beta)}, by 3-point Gauss-Legendre
    /// on each panel (the midpoint rule's O(h^2) error spoils small roll moments made of large
    /// cancelling parts).
    ComplexVector3 froude_krylov = ComplexVector3::Zero();
  };
  /// Fills `samples` for the incident wave of wave number `wave_k`, frequency `wave_omega` and
  /// heading sin(beta) = `sin_heading` (its vectors keep their capacity: the workspace reuses
  /// them).
  void incident_samples(double wave_k, double wave_omega, double sin_heading, IncidentSamples& samples) const;
  /// The frequency-free part of the influence at the free-surface points (y, 0), kept in the
  /// thread's workspace for this solver and these points.
  const PointGeometry& point_geometry(const std::vector<double>& points_y, Workspace& workspace) const;
  /// Full-contour source panel k: the hull panels, then the lid's.
  [[nodiscard]] const geometry::Panel& full_source_panel(std::size_t k) const;
  /// The deep-water potential at point q of `geometry` of unit source strength on each
  /// full-contour source panel (hull, then lid), the wave part's node terms computed once per
  /// node. Needs the workspace's node factors and full-contour chords of this frequency
  /// (assemble_wave_influence, free_surface_point_influence).
  void point_influence(const PointGeometry& geometry, Eigen::Index q, double wave_number, Workspace& workspace,
                       std::vector<std::complex<double>>& influence) const;
  /// The potential at each free-surface point (y, 0) of unit source strength on each
  /// full-contour source panel (finite depth included), into `rows` (points x sources). Needs the
  /// node factors of this frequency (assemble_wave_influence).
  void free_surface_point_influence(const std::vector<double>& points_y, double wave_number, Workspace& workspace,
                                    Eigen::Ref<Eigen::MatrixXcd> rows) const;
  /// Added mass, damping and the radiated far-field wave amplitudes from the modes' hull
  /// potentials and source strengths, with the source panels' far-field integrals.
  void add_radiation_results(Eigen::Ref<const Eigen::MatrixXcd> mode_potential, Eigen::Ref<const Eigen::MatrixXcd> mode_sigma,
                             Eigen::Ref<const Eigen::MatrixXcd> far_field_rows, FrequencyResult& result) const;
  /// Radiated (per unit motion) and diffracted wave elevations at the free-surface points, from
  /// the points' influence rows, the modes' source strengths and each heading's diffraction
  /// outputs (MeshSolution).
  void add_free_surface_elevations(Eigen::Ref<const Eigen::MatrixXcd> point_rows, Eigen::Ref<const Eigen::MatrixXcd> mode_sigma,
                                   Eigen::Ref<const Eigen::MatrixXcd> diffracted_point_potentials, FrequencyResult& result) const;
  /// No non-finite value leaves the solver: throws NumericalError naming the first bad output,
  /// the frequency, the wavelength and the longest panel.
  void check_finite(const FrequencyResult& result) const;
  /// Panels too long for the wavelength; a frequency near an irregular one with the lid off.
  void add_physics_warnings(FrequencyResult& result) const;

  void build(const geometry::Section& section);
  void precompute_rankine();
  void precompute_node_logs();
  void precompute_force_weights();
  /// One mesh's solve into `result` (the pair's shared workspace).
  void solve_single_mesh(const FrequencyRequest& request, Workspace& workspace, FrequencyResult& result) const;
  struct MeshSolution;  ///< one mesh's solutions on the full contour (section_solver.cpp)
  /// Views of the workspace for the request's mesh solution, zeroed.
  MeshSolution start_mesh_solution(const FrequencyRequest& request, Workspace& workspace) const;
  struct IncidentWaveKey;      ///< an incident wave's (k, sin beta) (section_solver.cpp)
  struct KeptIncidentWaves;    ///< the incident waves one solver saw on a thread (section_solver.cpp)
  /// The incident waves of the request's headings: their samples into the workspace, copied
  /// from those this solver kept on the thread where the wave is the same, and each heading's
  /// wave frequency omega_0 (its own at speed: `propagating` is the encounter's k0).
  void prepare_incident_waves(const FrequencyRequest& request, double propagating, Workspace& workspace) const;
  /// This solver's kept incident waves in the workspace (a fresh entry the first time).
  KeptIncidentWaves& kept_incident_waves(Workspace& workspace) const;
  /// The rows of the workspace's output_functionals for this request and frequency (the far
  /// fields' panel integrals towards port and starboard when the request asks for far fields,
  /// then the free-surface points' influence); returns their count.
  Eigen::Index prepare_output_functionals(const FrequencyRequest& request, double wave_number, double propagating,
                                          Workspace& workspace) const;
  /// One parity block's radiation and diffraction problems at wave number K: its system,
  /// right-hand sides, LU and solutions, added to `solution` on the full contour. Without the
  /// diffraction potentials (solution.need_diffraction_potentials false) the headings' outputs
  /// come from the block's adjoint functionals instead of their source strengths.
  void solve_parity_block(const ParityBlock& block, double omega, double wave_number, std::size_t n_headings, Workspace& workspace,
                          MeshSolution& solution) const;
  /// The diffraction right-hand sides -d(phi_I)/dn of the block's stored hull panels (their
  /// parity part on a symmetric section), a column per heading, rows n_hull.. (lid) zero.
  void fill_diffraction_data(const ParityBlock& block, std::size_t n_headings, Eigen::Ref<Eigen::MatrixXcd> data,
                             const Workspace& workspace) const;
  /// The block's functionals of the headings' source strengths, c^T sigma_D = (A^-T c)^T b:
  /// the force weights' hull integrals and the full-contour outputs folded onto the block, solved
  /// with A^T, then applied to each heading's right-hand side.
  void add_adjoint_diffraction_outputs(const ParityBlock& block, Eigen::Ref<const Eigen::MatrixXcd> weighted_map, std::size_t n_headings,
                                       Workspace& workspace, MeshSolution& solution) const;
  /// Heading h's exciting forces (direct and Haskind), scattered far fields and, when asked, the
  /// fixed body's mean drift, from the mesh's solutions, into `excitation` (its free-surface
  /// elevations are add_free_surface_elevations').
  void heading_excitation(const FrequencyRequest& request, std::size_t h, const MeshSolution& solution,
                          Eigen::Ref<const Eigen::MatrixXcd> mode_potential_length, Workspace& workspace, WaveExcitation& excitation) const;
  /// Refuses a request whose wave numbers or elevation points are invalid (all errors at once).
  void check_request(const FrequencyRequest& request) const;
  /// Wave part of the influence coefficients at wave number K (direct panels and, for symmetric
  /// sections, their mirror images) into the workspace's matrices.
  void assemble_wave_influence(double wave_number, Workspace& workspace) const;
  /// Its parts for one row i (collocation point of unknown i): the node terms into the
  /// workspace, then the row of the wave-part matrices from them. The node terms come in two
  /// builds of one body (section_solver.cpp): `Width` 4 compiled for AVX2 where the processor
  /// has it, else 2 for any x86-64; each term the same to the bit in both.
  void row_node_terms(int i, double wave_number, Workspace& workspace) const;
  template <int Width>
  void row_node_terms_in_lanes(int i, double wave_number, Workspace& workspace) const;
  void row_node_terms_in_four_lanes(int i, double wave_number, Workspace& workspace) const;
  void row_wave_influence(int i, double wave_number, Workspace& workspace) const;
  /// The panel of unknown j: hull panels, then lid panels.
  [[nodiscard]] const geometry::Panel& unknown_panel(int j) const;
  /// The system matrix of one parity block (hull rows: d(phi)/dn, lid rows: the lid condition)
  /// and the map from source strengths to hull potentials, from the Rankine and wave parts.
  void assemble_block_system(const ParityBlock& block, double wave_number, Workspace& workspace) const;
  [[nodiscard]] bool finite_depth() const noexcept { return options_.water_depth < waves::deep_water; }
  /// Adds the finite-depth terms ln(r3 / 2h) + R of every panel pair (rows: hull then lid
  /// collocation points; derivative rows: hull only) to the wave-part influence matrices, and
  /// those of the mirrored panels for symmetric sections. K = +inf: the infinite-frequency limit.
  /// `scratch` holds the terms' working storage (the thread's, so that a warm solve allocates
  /// nothing).
  void add_finite_depth_influence(double wave_number, Eigen::Ref<Eigen::MatrixXcd> potential, Eigen::Ref<Eigen::MatrixXcd> derivative,
                                  Eigen::Ref<Eigen::MatrixXcd> mirror_potential, Eigen::Ref<Eigen::MatrixXcd> mirror_derivative,
                                  FiniteDepthScratch& scratch) const;
  /// The same terms from every full-contour source panel at free-surface points (y, 0), added to
  /// `rows` (a row per point).
  void add_finite_depth_point_influence(double wave_number, const std::vector<double>& points_y, Workspace& workspace,
                                        Eigen::Ref<Eigen::MatrixXcd> rows) const;
  /// The finite-depth terms' field points (collocation points, hull then lid), their normals and
  /// source panels (the unknowns' panels, then on a symmetric section their mirror images), and
  /// the full contour's source panels for free-surface points: frequency-free, built once.
  void precompute_finite_depth_geometry();
  [[nodiscard]] Matrix3 infinite_frequency_added_mass_single_mesh() const;
  [[nodiscard]] Eigen::Matrix3d reference_transform() const;
  /// One mesh's hull pressures into `out` from the modes' and the headings' hull potentials (a
  /// column each).
  void single_mesh_hull_pressures(Eigen::Ref<const Eigen::MatrixXcd> mode_potential, Eigen::Ref<const Eigen::MatrixXcd> diffraction_potential,
                                  std::span<const IncidentSamples* const> incident_waves, double omega, HullPressures& out) const;

  SolverOptions options_;
  geometry::SectionProperties properties_;
  bool symmetric_ = false;
  std::vector<geometry::Panel> hull_;        ///< stored contour (starboard half if symmetric)
  std::vector<geometry::Panel> lid_;         ///< lid panels on the stored contour's waterline
  std::vector<geometry::Panel> mirrored_hull_;  ///< image of each stored hull panel (symmetric)
  std::vector<geometry::Panel> full_hull_;   ///< full contour hull panels
  std::vector<geometry::Panel> full_lid_;    ///< full lid
  std::vector<FullContourIndex> full_hull_index_;
  std::vector<FullContourIndex> full_lid_index_;
  /// Per full-contour hull panel and Gauss point: Gauss weight x length x (n_y, n_z, y n_z - z n_y).
  std::vector<std::array<std::array<double, 3>, 3>> froude_krylov_weights_;
  std::vector<Point2> nodes_;                ///< hull nodes then lid nodes
  std::vector<std::array<int, 2>> panel_nodes_;  ///< node indices of each unknown's panel
  /// node_log_geometry of every collocation point (rows: hull then lid) and node (columns), and of
  /// the mirrored nodes for symmetric sections: the frequency-free part of Log(w_hat).
  Eigen::MatrixXcd node_logs_, mirror_node_logs_;
  std::vector<ParityBlock> blocks_;
  std::vector<Point2> depth_fields_, depth_normals_;  ///< precompute_finite_depth_geometry
  std::vector<SourcePanel> depth_sources_, depth_point_sources_;
  std::vector<double> full_hull_corner_exponents_;  ///< the near-field drift's corner exponents along full_hull_
  double max_panel_length_ = 0.0;
  std::uint64_t identity_ = 0;  ///< distinct per constructed solver (copies share it): the workspaces' key
  std::shared_ptr<const SectionSolver> coarse_;  ///< mesh of N/2 for Richardson extrapolation
  /// The hull pressures' extrapolation from the pair's meshes (with coarse_).
  std::shared_ptr<const detail::HullPressureExtrapolation> pressure_extrapolation_;
};

}  // namespace seastrip::bem2d
