// quatregion paper: the seed paper's method end to end (Perumal 2011, Sec. 7): t' of a
// rotation, its region (Eq. 35), Arrangement 1, Display1, t'', Display2, % difference, and
// the exact answers side by side (paper_method.hpp).
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <quatregion/constants.hpp>
#include <quatregion/paper/method.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common.hpp"

namespace quatregion::cli {

namespace {

struct paper_params {
  bool vector_mode{false};        ///< the record is t' itself (--vector)
  euler_convention convention{};  ///< angle mode: the sequence of the record
  bool degrees{true};
  double alpha{0};  ///< the roll Arrangement 1 passes through (radians)
  paper_options<double> opt{paper_options<double>::faithful()};
  std::string preset{"faithful"};
};

double in_rad(double v, bool degrees) {
  return angle_to_radians(v, degrees);
}
double out_angle(double rad, bool degrees) {
  return degrees ? rad * deg_per_rad : rad;
}

paper_report<double> run_record(const double* f, const paper_params& p) noexcept {
  if (p.vector_mode) {
    return run_paper_method_vector(Eigen::Vector3d(f[0], f[1], f[2]), p.opt, p.alpha);
  }
  const euler_angles<double> e{in_rad(f[0], p.degrees), in_rad(f[1], p.degrees),
                               in_rad(f[2], p.degrees)};
  return run_paper_method(e, p.convention, p.opt, Eigen::Vector3d(2.0, 0.0, 0.0), p.alpha);
}

/// The conversion step runs the method once per record: the report goes to reports[i] (the
/// row's slot; a row cannot hold it) and the row keeps the input (v[0..3)).
void paper_block(const double* in, std::size_t n, row* out, const paper_params& p,
                 std::vector<paper_report<double>>& reports) {
  if (reports.size() < n) {
    reports.resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* f = in + 3 * i;
    row& r = out[i];
    r.v[0] = f[0];
    r.v[1] = f[1];
    r.v[2] = f[2];
    r.slot = i;
    reports[i] = run_record(f, p);
    const paper_report<double>& rep = reports[i];
    if (rep.status == paper_status::zero_vector) {
      r.error = "t' is the zero vector: no region";
    } else if (rep.status == paper_status::non_finite) {
      r.error = "the input gives a non-finite t'";
    }
  }
}

/// The report printed for a bad record (--on-error nan): every number NaN (the number guard
/// prints "nan", or null in JSON), so the row has the columns of a good one.
paper_report<double> nan_report(const paper_params& p) {
  const double n = std::numeric_limits<double>::quiet_NaN();
  paper_report<double> r;
  r.status = paper_status::non_finite;
  r.has_rotation = !p.vector_mode;
  r.q = quaternion<double>::wxyz(n, n, n, n);
  r.t = r.t_prime = r.t_double_prime = Eigen::Vector3d(n, n, n);
  r.arrangement1.angles = r.display1.angles = r.display2.angles = r.percent_difference = {n, n, n};
  r.exact_pointing = {n, n};
  r.exact_xyz.angles = {n, n, n};
  r.exact_xyz.status = euler_status::invalid_input;
  r.pointing_error = n;
  return r;
}

/// The words of a report: "error" for the NaN report.
std::string_view region_name(const paper_report<double>& rep) {
  return rep.ok() ? to_string(rep.region.value) : std::string_view("error");
}
std::string_view region_kind(const paper_report<double>& rep) {
  return rep.ok() ? to_string(kind(rep.region.value)) : std::string_view("error");
}
std::string_view xyz_status(const paper_report<double>& rep) {
  return rep.ok() ? to_string(rep.exact_xyz.status) : std::string_view("error");
}

std::string sequence_product(euler_convention c) {
  // The Eq. 26 product in the order the quaternions multiply.
  std::string s = "Q = ";
  const auto ax = c.axes();
  const char base = c.intrinsic() ? 'Z' : 'z';
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t i = c.intrinsic() ? k : 2 - k;
    s += k == 0 ? "Q_" : " Q_";
    s += static_cast<char>(base - 2 + static_cast<int>(ax[i]));
    s += "(a";
    s += static_cast<char>('1' + i);
    s += ')';
  }
  return s;
}

std::string options_summary(const paper_params& p) {
  const auto& o = p.opt;
  std::string s = "preset " + p.preset + ": ";
  if (!p.vector_mode) {
    s += o.product == sandwich_product::passive_table1 ? "t' = Q* t Q (passive, as Table 1)"
                                                       : "t' = Q t Q* (active, Eq. 19)";
    s += ", ";
  }
  s += o.pi == std::numbers::pi ? "pi exact" : "pi = " + rounded_text(o.pi);
  s += ", ";
  s += o.arithmetic == quaternion_arithmetic::matlab_blocks ? "MATLAB block arithmetic"
                                                            : "library arithmetic";
  s += ", Arrangement 2 ";
  s += to_string(o.arrangement2);
  s += ", zero tests ";
  s += o.a1_zero_tolerance == 0.0 ? "exact" : rounded_text(o.a1_zero_tolerance) + " |t'|";
  s += " / ";
  s += rounded_text(o.a2_zero_tolerance) + " |v|";
  return s;
}

constexpr std::size_t label_width = 36;
constexpr std::size_t value_width = 18;

void put_triple(output_writer& w, std::string_view label, std::array<std::string, 3> v,
                std::string_view note = {}) {
  put_padded(w, label, label_width, false);
  for (const std::string& s : v) {
    put_padded(w, s, value_width, true);
  }
  if (!note.empty()) {
    w.put("  ");
    w.put(note);
  }
  w.put('\n');
}

std::array<std::string, 3> angles3(const xyz_angles<double>& a, bool degrees) {
  return {angle_text(out_angle(a.alpha, degrees), degrees),
          angle_text(out_angle(a.beta, degrees), degrees),
          angle_text(out_angle(a.gamma, degrees), degrees)};
}

std::array<std::string, 3> vec3(const Eigen::Vector3d& v) {
  return {rounded_text(v.x()), rounded_text(v.y()), rounded_text(v.z())};
}

std::string signs_text(const region_result& r) {
  std::string s = "(";
  for (std::size_t k = 0; k < 3; ++k) {
    s += k == 0 ? "" : ", ";
    s += r.sign[k] > 0 ? '+' : r.sign[k] < 0 ? '-' : '0';
  }
  return s + ")";
}

void format_paper_text(const paper_report<double>& rep, const double* f, const paper_params& p,
                       output_writer& w) {
  const bool d = p.degrees;
  w.put("Perumal (2011) region method; ");
  w.put(options_summary(p));
  w.put("\n\n");
  if (p.vector_mode) {
    put_triple(w, "", {"X", "Y", "Z"});
    put_triple(w, "t' (given)", vec3(rep.t_prime));
    put_triple(w, "t = |t'| x", vec3(rep.t));
  } else {
    put_triple(w, "", {"a1", "a2", "a3"});
    put_triple(w, "input " + to_string(p.convention),
               {angle_text(f[0], d), angle_text(f[1], d), angle_text(f[2], d)});
    put_padded(w, "quaternion " + sequence_product(p.convention), label_width, false);
    w.put("\n");
    put_padded(w, "", label_width, false);
    for (const double c : {rep.q.w, rep.q.x, rep.q.y, rep.q.z}) {
      put_padded(w, rounded_text(c), value_width, true);
    }
    w.put("   (w, x, y, z)\n\n");
    put_triple(w, "", {"X", "Y", "Z"});
    put_triple(w, "t", vec3(rep.t));
    put_triple(w, p.opt.product == sandwich_product::passive_table1 ? "t' = Q* t Q" : "t' = Q t Q*",
               vec3(rep.t_prime));
  }
  put_padded(w, "region (Eq. 35)", label_width, false);
  w.put(region_name(rep));
  w.put("  ");
  w.put(region_kind(rep));
  w.put("  signs ");
  w.put(signs_text(rep.region));
  if (rep.arrangement1.region.value != rep.region.value) {
    w.put("  (Arrangement 1's exact tests: ");
    w.put(to_string(rep.arrangement1.region.value));
    w.put(')');
  }
  w.put("\n\n");
  put_triple(w, "", {"alpha", "beta", "gamma"});
  put_triple(w, "Arrangement 1 (Euler XYZ of t')", angles3(rep.arrangement1.angles, d),
             rep.arrangement1.switched ? "(octant threshold fired)" : "");
  put_triple(w, "Display1 (Arrangement 2 of t')", angles3(rep.display1.angles, d));
  put_triple(w, "t'' = A_z(g) A_y(b) A_x(a) t", vec3(rep.t_double_prime), "(X, Y, Z)");
  put_triple(w, "Display2 (Arrangement 2 of t'')", angles3(rep.display2.angles, d));
  put_triple(w, "% difference (Display1 vs 2)",
             {rounded_text(rep.percent_difference.alpha) + "%",
              rounded_text(rep.percent_difference.beta) + "%",
              rounded_text(rep.percent_difference.gamma) + "%"});
  w.put('\n');
  put_triple(w, "the paper's answer beside the exact", {"roll", "pitch", "yaw"});
  put_triple(w, "paper: Arrangement 1 (a, b, g)",
             {angle_text(out_angle(rep.arrangement1.angles.alpha, d), d),
              angle_text(out_angle(rep.arrangement1.angles.beta, d), d),
              angle_text(out_angle(rep.arrangement1.angles.gamma, d), d)},
             "(roll passed through, not computed)");
  put_triple(w, "exact: pointing of t'",
             {"-", angle_text(out_angle(rep.exact_pointing.pitch, d), d),
              angle_text(out_angle(rep.exact_pointing.yaw, d), d)},
             "(t' alone fixes no roll)");
  if (rep.has_rotation) {
    put_triple(w, "exact: XYZ Euler of the rotation",
               {angle_text(out_angle(rep.exact_xyz.angles.first, d), d),
                angle_text(out_angle(rep.exact_xyz.angles.second, d), d),
                angle_text(out_angle(rep.exact_xyz.angles.third, d), d)},
               std::string(to_string(rep.exact_xyz.status)));
    if (p.opt.product == sandwich_product::passive_table1) {
      // The rotation taking t to t' is Q* under Table 1's passive sandwich: say so here.
      w.put("  (of Q*, the inverse of the input's rotation Q: t' = Q* t Q as in Table 1)\n");
    }
  }
  put_padded(w, "error of the paper's method", label_width, false);
  w.put("pointing error ");
  w.put(angle_text(out_angle(rep.pointing_error, d), d));
  w.put(" (angle between t' and t'')");
}

void put_csv_numbers(output_writer& w, std::initializer_list<double> v) {
  for (const double x : v) {
    w.put(',');
    w.number(x);
  }
}

void format_paper_csv(const paper_report<double>& rep, const double* f, const paper_params& p,
                      output_writer& w) {
  const bool d = p.degrees;
  auto a = [d](double rad) { return out_angle(rad, d); };
  w.put(p.vector_mode ? std::string_view("vector") : std::string_view(to_string(p.convention)));
  put_csv_numbers(w, {f[0], f[1], f[2]});
  if (rep.has_rotation) {
    put_csv_numbers(w, {rep.q.w, rep.q.x, rep.q.y, rep.q.z});
  } else {
    w.put(",,,,");
  }
  put_csv_numbers(w, {rep.t_prime.x(), rep.t_prime.y(), rep.t_prime.z()});
  w.put(',');
  w.number(rep.ok() ? number(rep.region.value) : std::numeric_limits<double>::quiet_NaN());
  w.put(',');
  w.put(region_name(rep));
  const auto& a1 = rep.arrangement1.angles;
  const auto& d1 = rep.display1.angles;
  const auto& d2 = rep.display2.angles;
  const auto& pc = rep.percent_difference;
  put_csv_numbers(w, {a(a1.alpha), a(a1.beta), a(a1.gamma), a(d1.alpha), a(d1.beta), a(d1.gamma),
                      rep.t_double_prime.x(), rep.t_double_prime.y(), rep.t_double_prime.z(),
                      a(d2.alpha), a(d2.beta), a(d2.gamma), pc.alpha, pc.beta, pc.gamma,
                      a(rep.exact_pointing.yaw), a(rep.exact_pointing.pitch)});
  if (rep.has_rotation) {
    put_csv_numbers(w, {a(rep.exact_xyz.angles.first), a(rep.exact_xyz.angles.second),
                        a(rep.exact_xyz.angles.third)});
    w.put(',');
    w.put(xyz_status(rep));
  } else {
    w.put(",,,,");
  }
  w.put(',');
  w.number(a(rep.pointing_error));
}

void json_triple(output_writer& w, std::string_view key, std::array<double, 3> v,
                 bool first = false) {
  w.put(first ? "\"" : ",\"");
  w.put(key);
  w.put("\":[");
  for (std::size_t k = 0; k < 3; ++k) {
    w.put(k == 0 ? "" : ",");
    w.number(v[k]);
  }
  w.put(']');
}

void format_paper_json(const paper_report<double>& rep, const double* f, const paper_params& p,
                       output_writer& w) {
  const bool d = p.degrees;
  auto a = [d](double rad) { return out_angle(rad, d); };
  auto tri = [&a](const xyz_angles<double>& x) {
    return std::array<double, 3>{a(x.alpha), a(x.beta), a(x.gamma)};
  };
  w.put("{\"preset\":\"");
  w.put(p.preset);
  w.put("\",\"unit\":\"");
  w.put(d ? "deg" : "rad");
  w.put("\",");
  if (p.vector_mode) {
    json_triple(w, "vector", {f[0], f[1], f[2]}, true);
  } else {
    w.put("\"sequence\":\"");
    w.put(to_string(p.convention));
    w.put("\",");
    json_triple(w, "angles", {f[0], f[1], f[2]}, true);
    w.put(",\"quaternion\":[");
    w.number(rep.q.w);
    for (const double c : {rep.q.x, rep.q.y, rep.q.z}) {
      w.put(',');
      w.number(c);
    }
    w.put(']');
  }
  json_triple(w, "t", {rep.t.x(), rep.t.y(), rep.t.z()});
  json_triple(w, "t_prime", {rep.t_prime.x(), rep.t_prime.y(), rep.t_prime.z()});
  w.put(",\"region\":");
  w.number(rep.ok() ? number(rep.region.value) : std::numeric_limits<double>::quiet_NaN());
  w.put(",\"region_name\":\"");
  w.put(region_name(rep));
  w.put("\",\"region_kind\":\"");
  w.put(region_kind(rep));
  w.put("\"");
  json_triple(w, "arrangement1", tri(rep.arrangement1.angles));
  json_triple(w, "display1", tri(rep.display1.angles));
  json_triple(w, "t_double_prime",
              {rep.t_double_prime.x(), rep.t_double_prime.y(), rep.t_double_prime.z()});
  json_triple(w, "display2", tri(rep.display2.angles));
  json_triple(
      w, "percent_difference",
      {rep.percent_difference.alpha, rep.percent_difference.beta, rep.percent_difference.gamma});
  w.put(",\"exact_pointing\":{\"yaw\":");
  w.number(a(rep.exact_pointing.yaw));
  w.put(",\"pitch\":");
  w.number(a(rep.exact_pointing.pitch));
  w.put('}');
  if (rep.has_rotation) {
    w.put(",\"exact_xyz\":{\"roll\":");
    w.number(a(rep.exact_xyz.angles.first));
    w.put(",\"pitch\":");
    w.number(a(rep.exact_xyz.angles.second));
    w.put(",\"yaw\":");
    w.number(a(rep.exact_xyz.angles.third));
    w.put(",\"status\":\"");
    w.put(xyz_status(rep));
    w.put("\"}");
  }
  w.put(",\"pointing_error\":");
  w.number(a(rep.pointing_error));
  w.put(",\"roll\":\"passed through, not computed\"}");
}

template <class E>
E choice(std::string_view option, const std::string& value,
         std::initializer_list<std::pair<std::string_view, E>> names) {
  std::string list;
  for (const auto& [n, e] : names) {
    if (value == n) {
      return e;
    }
    list += list.empty() ? "" : " or ";
    list += n;
  }
  throw cli_error{2, std::string(option) + " \"" + printable(value) + "\": use " + list};
}

}  // namespace

/// What the user asked for.
struct paper_command_options {
  io_options io;
  std::string seq;
  std::vector<std::string> vector;
  const CLI::Option* vector_option{nullptr};  ///< given (bare --vector streams vectors)?
  std::string preset{"faithful"};
  std::string sandwich, pi, thresholds, arrangement2, arithmetic, a1_tol, a2_tol;
  std::string alpha{"0"};
};

int run_paper(const paper_command_options& o);

/// The options.
command setup_paper(CLI::App& app) {
  auto o = std::make_shared<paper_command_options>();
  CLI::App* sub = app.add_subcommand(
      "paper",
      "the paper's region method end to end (t', region, Arrangements 1 and 2, Table 1's "
      "% difference) beside the exact answer");
  sub->add_option("-s,--seq", o->seq,
                  "Euler sequence of the input angles (scipy style: ZYX intrinsic, zyx extrinsic); "
                  "Q is the Eq. 26 product of the angles in sequence order")
      ->type_name("SEQ");
  o->vector_option =
      sub->add_option("--vector", o->vector,
                      "the input is the visualizing vector t' itself (X Y Z): only its region and "
                      "the arrangements are shown (t = |t'| x); bare --vector streams vectors")
          ->expected(0, 3)
          ->type_name("X Y Z");
  sub->add_option("--preset", o->preset,
                  "faithful (default: reproduces Table 1) or corrected (every quirk fixed)")
      ->type_name("NAME");
  sub->add_option("--sandwich", o->sandwich,
                  "active (t' = Q t Q*, Eq. 19) or passive (t' = Q* t Q, what Table 1 used)")
      ->type_name("S");
  sub->add_option("--pi", o->pi, "paper (3.142, as printed) or exact")->type_name("P");
  sub->add_option("--thresholds", o->thresholds,
                  "octant thresholds of Arrangement 1: absolute (|gamma| >= 40...; Table 1) or "
                  "printed (gamma >= 40... literally)")
      ->type_name("T");
  sub->add_option(
         "--arrangement2", o->arrangement2,
         "Arrangement 2 formulas: table (as Table 1, with the author's quirks) or geometric")
      ->type_name("V");
  sub->add_option(
         "--arithmetic", o->arithmetic,
         "matlab (the MATLAB blocks' operation order: Table 1's 1e-16 residues) or library")
      ->type_name("A");
  sub->add_option("--a1-tol", o->a1_tol,
                  "Arrangement 1 zero test, relative to |t'| (faithful: 0, exact tests)")
      ->type_name("T");
  sub->add_option(
         "--a2-tol", o->a2_tol,
         "Arrangement 2 (and displayed region) zero test, relative to |v| (faithful: 5e-4)")
      ->type_name("T");
  sub->add_option("--alpha", o->alpha,
                  "the roll that Arrangement 1 passes through (\"alpha = alpha\"; default 0)")
      ->type_name("A");
  add_io_options(sub, o->io,
                 io_features{true, false, false, "A1 A2 A3",
                             "the three angles in sequence order (degrees unless --rad); without "
                             "values, records stream from --input or stdin"});
  sub->footer(
      "Example (Table 1, row 1; put -- before values that start with '-'):\n"
      "  $ quatregion paper --seq ZYX -- -78.3 -33.3 85.5\n"
      "  ... t' = Q* t Q    0.338982228502  -0.0683254158394   -1.96987885067\n"
      "  ... region (Eq. 35)   Oct(1)  octant  signs (+, -, -)\n"
      "  ... Display1 (Arrangement 2 of t')   -1.98651262339°   80.2360121457°   -11.3958759442°\n"
      "  $ quatregion paper --vector 0 -1 2\n"
      "  (region Quad(13) and the arrangements of t' = (0, -1, 2))\n"
      "The method finds the yaw and pitch of ONE vector t' = M t (t = [2 0 0]); the roll is\n"
      "passed through, never computed. The exact answer is shown beside it: the pointing\n"
      "angles of t', the XYZ Euler angles (roll, pitch, yaw = to_euler(rotation, xyz)) and the\n"
      "method's pointing error (angle between t' and t'').\n"
      "csv columns (one line per record; --vector leaves the quaternion and XYZ columns empty):\n"
      "  sequence,a1,a2,a3,qw,qx,qy,qz,tp_x,tp_y,tp_z,region,region_name,\n"
      "  a1_alpha,a1_beta,a1_gamma,d1_alpha,d1_beta,d1_gamma,tpp_x,tpp_y,tpp_z,\n"
      "  d2_alpha,d2_beta,d2_gamma,pct_alpha,pct_beta,pct_gamma,exact_yaw,exact_pitch,\n"
      "  xyz_roll,xyz_pitch,xyz_yaw,xyz_status,pointing_error\n"
      "(angles in degrees unless --rad; pct_* in percent; a1_* = Arrangement 1, d1_/d2_* =\n"
      "Display1/Display2, tp = t', tpp = t'').\n"
      "Options after --preset override it one by one.");
  return command{sub, [o] { return run_paper(*o); }, &o->io.values};
}

/// The work: the options into paper_params, then the records through the method.
int run_paper(const paper_command_options& o) {
  paper_params p;
  p.degrees = !o.io.rad;
  p.opt = preset_option("--preset", o.preset);
  p.preset = o.preset;
  if (!o.sandwich.empty()) {
    p.opt.product = choice<sandwich_product>(
        "--sandwich", o.sandwich,
        {{"active", sandwich_product::active_eq19}, {"passive", sandwich_product::passive_table1}});
  }
  if (!o.pi.empty()) {
    p.opt.pi = choice<double>("--pi", o.pi, {{"paper", 3.142}, {"exact", std::numbers::pi}});
  }
  if (!o.thresholds.empty()) {
    p.opt.thresholds =
        choice<threshold_reading>("--thresholds", o.thresholds,
                                  {{"absolute", threshold_reading::absolute_gamma},
                                   {"printed", threshold_reading::signed_as_printed}});
  }
  if (!o.arrangement2.empty()) {
    p.opt.arrangement2 = choice<arrangement2_variant>(
        "--arrangement2", o.arrangement2,
        {{"table", arrangement2_variant::table}, {"geometric", arrangement2_variant::geometric}});
  }
  if (!o.arithmetic.empty()) {
    p.opt.arithmetic =
        choice<quaternion_arithmetic>("--arithmetic", o.arithmetic,
                                      {{"matlab", quaternion_arithmetic::matlab_blocks},
                                       {"library", quaternion_arithmetic::library}});
  }
  for (auto [opt, val, dst] : {std::tuple{"--a1-tol", &o.a1_tol, &p.opt.a1_zero_tolerance},
                               std::tuple{"--a2-tol", &o.a2_tol, &p.opt.a2_zero_tolerance}}) {
    if (!val->empty()) {
      *dst = number_option(opt, *val);
      if (!(*dst >= 0.0)) {
        throw cli_error{2, std::string(opt) + " \"" + printable(*val) + "\": must be >= 0"};
      }
    }
  }
  if (!o.sandwich.empty() || !o.pi.empty() || !o.thresholds.empty() || !o.arrangement2.empty() ||
      !o.arithmetic.empty() || !o.a1_tol.empty() || !o.a2_tol.empty()) {
    p.preset += " with overrides";
  }
  p.alpha = in_rad(number_option("--alpha", o.alpha), p.degrees);
  p.vector_mode = o.vector_option->count() > 0;
  io_options io_opt = o.io;
  if (p.vector_mode) {
    if (!o.seq.empty()) {
      throw cli_error{2, "give --seq (angles) or --vector (t'), not both"};
    }
    // --vector X Y Z and --vector with positional values are the same record.
    // (CLI11 stores "" for a bare --vector: then t' vectors stream from --input or stdin.)
    std::vector<std::string> given;
    for (const std::string& v : o.vector) {
      if (!v.empty()) {
        given.push_back(v);
      }
    }
    io_opt.values.insert(io_opt.values.begin(), given.begin(), given.end());
  } else {
    if (o.seq.empty()) {
      throw cli_error{2, "--seq is required (or --vector X Y Z for a given t')"};
    }
    p.convention = convention_option("--seq", o.seq);
  }
  command_io io;
  io.in_fields = 3;
  io.in_names = p.vector_mode ? "X Y Z" : "three angles";
  io.degree_fields = !p.vector_mode && p.degrees ? 7U : 0U;
  io.kind = output_kind::custom;
  io.degrees = p.degrees;
  // The reports of the block being printed: computed once by the conversion, read by the
  // formatter (both run on the formatting thread, one block at a time).
  io.rows_hold_results = false;
  auto reports = std::make_shared<std::vector<paper_report<double>>>();
  const paper_report<double> bad = nan_report(p);
  io.convert = [p, reports](const double* in, std::size_t n, row* out) {
    paper_block(in, n, out, p, *reports);
  };
  io.format_row = [p, reports, bad](const row& r, format f, bool single, output_writer& w) {
    const paper_report<double>& rep = r.ok() ? (*reports)[r.slot] : bad;
    switch (f) {
      case format::text:
        if (single) {
          format_paper_text(rep, r.v.data(), p, w);
        } else {
          // One line per record in a stream: the headline numbers.
          w.put(region_name(rep));
          w.put("  A1 ");
          for (const std::string& s : angles3(rep.arrangement1.angles, p.degrees)) {
            put_padded(w, s, 17, true);
          }
          w.put("  D1 ");
          for (const std::string& s : angles3(rep.display1.angles, p.degrees)) {
            put_padded(w, s, 17, true);
          }
          w.put("  error ");
          w.put(angle_text(out_angle(rep.pointing_error, p.degrees), p.degrees));
        }
        return;
      case format::csv:
        format_paper_csv(rep, r.v.data(), p, w);
        return;
      case format::json:
        format_paper_json(rep, r.v.data(), p, w);
        return;
    }
  };
  return run_command(io_opt, io);
}

}  // namespace quatregion::cli
