#include "../bindings.hpp"
#include "matgrasp/grasp/trial.hpp"

using namespace matgrasp;

namespace {

// (G, 4, 4) float64 from the (G, 16) row-major rows.
py::array_t<double> poses_of(const GraspTrials& t) {
  py::array_t<double> out({static_cast<py::ssize_t>(t.size()), py::ssize_t{4}, py::ssize_t{4}});
  std::copy(t.poses.data(), t.poses.data() + t.poses.size(), out.mutable_data());
  return out;
}

}  // namespace

void expose_trial(py::module_& m) {
  py::enum_<GraspStatus>(m, "GraspStatus", "Outcome of a grasp trial.")
      .value("force_closure", GraspStatus::force_closure, "epsilon > 0")
      .value("not_force_closure", GraspStatus::not_force_closure, ">= 2 contacts, epsilon 0")
      .value("no_contact", GraspStatus::no_contact, "fewer than 2 contacts after closing")
      .value("collision_after_retract", GraspStatus::collision_after_retract,
             "still colliding after max_retract: nothing else tried")
      .value("support_collision", GraspStatus::support_collision,
             "the hand cannot be placed clear of the support plane (the table)");

  py::class_<GraspTrialOptions>(m, "GraspTrialOptions")
      .def(py::init<>())
      .def_readwrite("quality", &GraspTrialOptions::quality, "QualityOptions: mu, cone_edges, method")
      .def_readwrite("retract_step", &GraspTrialOptions::retract_step, "metres")
      .def_readwrite("max_retract", &GraspTrialOptions::max_retract, "metres")
      .def_readwrite("gap_tolerance", &GraspTrialOptions::gap_tolerance, "metres")
      .def_readwrite("contact_distance", &GraspTrialOptions::contact_distance, "metres")
      .def_readwrite("cluster_radius", &GraspTrialOptions::cluster_radius, "metres")
      .def_readwrite("patch_grid", &GraspTrialOptions::patch_grid,
                     "0 = point contacts; n = n x n grid per touching flat face (box, mesh hull); -1 = the hand's own "
                     "(3 for a gripper, 0 otherwise)")
      .def_readwrite("self_collision", &GraspTrialOptions::self_collision, "closing DoFs also stop at hand-hand contact")
      .def_readwrite("centre_on_object", &GraspTrialOptions::centre_on_object,
                     "a DoF closing two opposing jaws keeps closing after the first touches, the hand moving so "
                     "that jaw stays put, until the other touches (a gripper centring on a free object)")
      .def_readwrite("lift_off_support", &GraspTrialOptions::lift_off_support,
                     "a grasp the support stopped is tried again with the hand lifted off it")
      .def_readwrite("support_normal", &GraspTrialOptions::support_normal,
                     "(3,) the table's plane normal in the object frame, pointing into the object's side; zero = no table")
      .def_readwrite("support_offset", &GraspTrialOptions::support_offset,
                     "metres: the table is the plane support_normal . x = support_offset")
      .def_readwrite("palm_clearance", &GraspTrialOptions::palm_clearance,
                     "metres: the palm and base (no DoF moves them) are kept this much farther above the support than the fingers")
      .def_readwrite("threads", &GraspTrialOptions::threads);
  m.def("_check", py::overload_cast<const GraspTrialOptions&>(&check), py::arg("options"));
  m.def("_resolved_patch_grid", &resolved_patch_grid, py::arg("hand"), py::arg("options"),
        "the patch_grid a trial of this hand uses: options.patch_grid, or for -1 the hand's own");

  py::class_<GraspTrials>(m, "GraspTrials", "Grasp trials, one row per candidate (G rows, D hand DoFs).")
      .def_property_readonly("poses", &poses_of, "(G, 4, 4) hand base in the object frame after the retract")
      .def_readonly("joint_values", &GraspTrials::joint_values, "(G, D) closed DoF values")
      .def_readonly("approach_joint_values", &GraspTrials::approach_joint_values,
                    "(G, D) DoF values to approach with: open, fingers that would cross the support curled off it")
      .def_readonly("epsilon", &GraspTrials::epsilon, "(G,) 0 unless force closure")
      .def_readonly("volume", &GraspTrials::volume, "(G,) GWS volume (NaN unless quality.method is hull)")
      .def_readonly("retract", &GraspTrials::retract, "(G,) metres backed out along -approach")
      .def_readonly("status_codes", &GraspTrials::status, "(G,) int8 GraspStatus values")
      .def_property_readonly("status", [](const GraspTrials& t) {
             return bind::names_of(t.status, [](std::int8_t s) { return to_string(static_cast<GraspStatus>(s)); });
           }, "(G,) GraspStatus names")
      .def_property_readonly("force_closure", [](const GraspTrials& t) {
             return Eigen::Matrix<bool, Eigen::Dynamic, 1>(
                 t.status.array() == static_cast<std::int8_t>(GraspStatus::force_closure));
           }, "(G,) bool")
      .def_readonly("contact_offsets", &GraspTrials::contact_offsets,
                    "(G + 1,) int64: contacts of grasp g are rows offsets[g]:offsets[g+1]")
      .def_readonly("contact_points", &GraspTrials::contact_points, "(C, 3) object-side contact points, metres")
      .def_readonly("contact_normals", &GraspTrials::contact_normals, "(C, 3) unit inward object normals")
      .def("contacts", [](const GraspTrials& t, Eigen::Index g) {
             if (g < 0 || g >= t.size())
               throw py::index_error("contacts: trial " + std::to_string(g) + " of " + std::to_string(t.size()));
             const auto a = t.contact_offsets[g], n = t.contact_offsets[g + 1] - a;
             return py::make_tuple(Points(t.contact_points.middleRows(a, n)), Points(t.contact_normals.middleRows(a, n)));
           }, py::arg("g"), "(C, 3) contact points and (C, 3) inward normals of trial g")
      .def("__len__", &GraspTrials::size)
      .def("__repr__", [](const GraspTrials& t) {
        Eigen::Index fc = 0;
        for (Eigen::Index i = 0; i < t.size(); ++i) fc += t.status[i] == 0;
        const std::string best = fc ? ", best epsilon " + bind::fixed(t.epsilon.maxCoeff()) : "";
        return "<GraspTrials " + std::to_string(t.size()) + " trials, " + std::to_string(fc) + " force closure" +
               best + ">";
      });

  m.def("_try_grasps", &try_grasps, py::arg("object"), py::arg("hand"), py::arg("candidates"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>());
  m.def("_candidates_from_arrays",
        [](const Points& targets, const Points& approaches, const Points& orientations) {
          Candidates c;
          c.targets = targets;
          c.approaches = approaches;
          c.orientations = orientations;
          const Eigen::Index n = targets.rows();
          c.classes = Eigen::Matrix<std::int8_t, Eigen::Dynamic, 1>::Constant(n, static_cast<std::int8_t>(SymmetryClass::filtered));
          c.sphere_index = IndexVector::Constant(n, -1);
          c.rho = Vector::Constant(n, std::numeric_limits<double>::quiet_NaN());
          return c;
        },
        py::arg("targets"), py::arg("approaches"), py::arg("orientations"),
        "Candidates from (M, 3) arrays of your own (class 'filtered', no seed sphere)");
}
