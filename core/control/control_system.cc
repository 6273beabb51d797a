// Compilation and evaluation of control block diagrams (see control_system.h).
#include "core/control/control_system.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "core/control/plugin_loader.h"
#include "core/linear/polynomial_realization.h"
#include "core/model/load_function.h"
#include "core/model/model_spec.h"

namespace flexdyn::control {
namespace {

constexpr double kSampleTolerance = 1e-9;  // relative to the sample period

// Signal names in full (flexdyn::Quote shortens long values).
std::string Quote(const std::string& s) { return "'" + s + "'"; }

bool IsAllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool SampleHit(const SampleTime& st, double t) {
  const double tol = kSampleTolerance * st.period;
  if (t < st.offset - tol) return false;
  const double k = std::round((t - st.offset) / st.period);
  return std::abs(st.offset + k * st.period - t) <= tol;
}

double NextHit(const SampleTime& st, double t) {
  const double tol = kSampleTolerance * st.period;
  if (t < st.offset - tol) return st.offset;
  double k = std::floor((t - st.offset) / st.period);
  double candidate = st.offset + k * st.period;
  while (candidate <= t + tol) {
    k += 1.0;
    candidate = st.offset + k * st.period;
  }
  return candidate;
}

// One scalar of a block's input vector or a command's source.
struct Element {
  enum class Kind { kSignal, kBlock, kTime };
  Kind kind = Kind::kTime;
  int index = 0;   // signal index or block-output slot
  int noise = -1;  // exogenous index of an R_s injection on this signal, or -1
};

// A parsed reference: target block (global index) or signal, plus selector.
struct ParsedRef {
  int block = -1;      // global block index, or -1
  int signal = -1;     // signal index, or -1
  bool time = false;
  std::string selector;  // inside [...], empty = whole
  bool ok = false;
};

}  // namespace

struct ControlSystem::Impl {
  struct Block {
    BlockSpec spec;
    int controller = 0;
    std::string field;      // "controllers[c].blocks[name]"
    std::string full_name;  // "control.c.b"
    std::vector<ParsedRef> refs;
    std::vector<int> ref_widths;
    std::vector<Element> in;
    int width_in = 0, width_out = -1;
    int y_offset = 0;
    int xc_offset = 0, nxc = 0;
    int xd_offset = 0, nxd = 0;
    bool feedthrough = true;
    bool sampled = false;
    SampleTime sample;
    Eigen::MatrixXd A, B, C, D;
    Eigen::VectorXd x0;
    LoadFunction function;
    std::unique_ptr<PluginInstance> plugin;
    double tracking_gain = 1.0;
    bool has_integral = false, has_filter = false;
  };

  std::vector<std::string> signal_names, command_names;
  std::vector<int> used_signals, driven_commands;
  std::vector<Block> blocks;
  std::vector<int> order;
  int num_y = 0;
  std::vector<std::string> xc_names, xd_names, y_names;
  Eigen::VectorXd xc0, xd0;
  std::vector<SampleTime> sample_times;
  std::vector<std::string> exo_names;
  std::vector<ControllerRoles> roles;
  struct Command {
    int command = 0;
    Element source;
    int rt = -1;  // exogenous R_T index, or -1
    int controller = 0;
  };
  std::vector<Command> commands;
  std::vector<int> pwm_blocks;

  // --- evaluation -------------------------------------------------------------------------------
  struct Context {
    double t;
    const Eigen::VectorXd& x_c;
    const Eigen::VectorXd& x_d;
    const Eigen::VectorXd& signals;
    const Eigen::VectorXd* exo;
    std::vector<double> y;
    Eigen::VectorXd* x_d_next = nullptr;  // set during UpdateDiscrete
  };

  double Value(const Context& c, const Element& e) const {
    double v = 0.0;
    switch (e.kind) {
      case Element::Kind::kTime: v = c.t; break;
      case Element::Kind::kSignal: v = c.signals(e.index); break;
      case Element::Kind::kBlock: v = c.y[e.index]; break;
    }
    if (e.noise >= 0 && c.exo != nullptr && c.exo->size() > 0) v += (*c.exo)(e.noise);
    return v;
  }
  Eigen::VectorXd Inputs(const Context& c, const Block& b) const {
    Eigen::VectorXd u(b.width_in);
    for (int i = 0; i < b.width_in; ++i) u(i) = Value(c, b.in[i]);
    return u;
  }

  static double Clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

  void CheckSizes(const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                  const Eigen::VectorXd& signals, const Eigen::VectorXd* exo) const {
    if (x_c.size() != xc0.size() || x_d.size() != xd0.size() ||
        signals.size() != static_cast<Eigen::Index>(signal_names.size()) ||
        (exo != nullptr && exo->size() != 0 &&
         exo->size() != static_cast<Eigen::Index>(exo_names.size())))
      throw std::invalid_argument(
          "ControlSystem: argument sizes (x_c " + std::to_string(x_c.size()) + ", x_d " +
          std::to_string(x_d.size()) + ", signals " + std::to_string(signals.size()) +
          ") do not match the compiled system (" + std::to_string(xc0.size()) + ", " +
          std::to_string(xd0.size()) + ", " + std::to_string(signal_names.size()) + ")");
  }

  void PluginStatus(const Block& b, int status, const char* what) const {
    if (status != 0)
      throw std::runtime_error("control block '" + b.full_name + "': plugin " + what +
                               "() returned error code " + std::to_string(status));
  }

  // Outputs of block b into c->y; at a sample hit (update == true) also the next x_d.
  void BlockOutputs(Context* c, const Block& b, bool update) const {
    double* y = c->y.data() + b.y_offset;
    const BlockSpec& s = b.spec;
    const double* xc = c->x_c.data() + b.xc_offset;
    const double* xd = c->x_d.data() + b.xd_offset;
    const int w = b.width_out;
    const bool hit = update && b.sampled && SampleHit(b.sample, c->t);
    double* xn = update ? c->x_d_next->data() + b.xd_offset : nullptr;
    switch (s.type) {
      case BlockType::kGain: {
        const Eigen::VectorXd u = Inputs(*c, b);
        if (b.A.rows() == 1 && b.A.cols() == 1) {
          for (int i = 0; i < w; ++i) y[i] = b.A(0, 0) * u(i);
        } else {
          Eigen::Map<Eigen::VectorXd>(y, w) = b.A * u;
        }
        break;
      }
      case BlockType::kSum: {
        const Eigen::VectorXd u = Inputs(*c, b);
        for (int i = 0; i < w; ++i) y[i] = 0.0;
        for (size_t r = 0; r < b.ref_widths.size(); ++r)
          for (int i = 0; i < w; ++i) y[i] += s.signs[r] * u(static_cast<int>(r) * w + i);
        break;
      }
      case BlockType::kConstant:
        for (int i = 0; i < w; ++i) y[i] = s.value(i);
        break;
      case BlockType::kFunction:
        y[0] = b.function.Value(c->t);
        break;
      case BlockType::kPid: {
        // CR-144020 eq. II-4 auxiliary states: integral I and derivative filter f per channel.
        const Eigen::VectorXd e = Inputs(*c, b);
        for (int i = 0; i < w; ++i) {
          double u = s.pid.kp * e(i);
          if (b.has_integral) u += xc[i];
          if (b.has_filter) u += s.pid.kd * (e(i) - xc[(b.has_integral ? w : 0) + i]) /
                                 s.pid.derivative_time_constant;
          y[i] = Clamp(u, s.pid.output_min, s.pid.output_max);
        }
        break;
      }
      case BlockType::kSaturation: {
        const Eigen::VectorXd u = Inputs(*c, b);
        for (int i = 0; i < w; ++i) y[i] = Clamp(u(i), s.lower, s.upper);
        break;
      }
      case BlockType::kDeadband: {
        const Eigen::VectorXd u = Inputs(*c, b);
        for (int i = 0; i < w; ++i)
          y[i] = u(i) > s.upper ? u(i) - s.upper : (u(i) < s.lower ? u(i) - s.lower : 0.0);
        break;
      }
      case BlockType::kRateLimit:
        for (int i = 0; i < w; ++i) y[i] = xc[i];
        break;
      case BlockType::kTransferFunction:
      case BlockType::kStateSpace: {
        const Eigen::VectorXd u = Inputs(*c, b);
        Eigen::Map<Eigen::VectorXd> yv(y, w);
        yv = b.D * u;
        if (b.nxc > 0) yv += b.C * Eigen::Map<const Eigen::VectorXd>(xc, b.nxc);
        break;
      }
      case BlockType::kDiscreteTransferFunction:
      case BlockType::kDiscreteStateSpace: {
        const int n = static_cast<int>(b.A.rows());
        if (hit) {
          // Zero-order hold: y[k] = C x[k] + D u(t_k) held until the next hit;
          // x[k+1] = A x[k] + B u(t_k).
          const Eigen::VectorXd u = Inputs(*c, b);
          const Eigen::Map<const Eigen::VectorXd> x(xd, n);
          Eigen::VectorXd yk = b.D * u;
          if (n > 0) yk += b.C * x;
          Eigen::VectorXd x_next = b.B * u;
          if (n > 0) x_next += b.A * x;
          for (int i = 0; i < n; ++i) xn[i] = x_next(i);
          for (int i = 0; i < w; ++i) xn[n + i] = yk(i);
        }
        const double* hold = (hit ? xn : xd) + n;
        for (int i = 0; i < w; ++i) y[i] = hold[i];
        break;
      }
      case BlockType::kDiscretePid: {
        // x_d per channel group: I, e_prev, d_prev, started, hold (each w wide).
        if (hit) {
          const Eigen::VectorXd e = Inputs(*c, b);
          const double T = b.sample.period;
          const double tf = s.pid.derivative_time_constant;
          for (int i = 0; i < w; ++i) {
            const double I = xd[i], e_prev = xd[w + i], d_prev = xd[2 * w + i];
            const bool started = xd[3 * w + i] != 0.0;
            // Backward difference of kd s/(tf s + 1): (tf + T) d[k] = tf d[k-1] + kd (e[k]-e[k-1]).
            const double d = started ? (tf * d_prev + s.pid.kd * (e(i) - e_prev)) / (tf + T) : 0.0;
            const double u_unsat = s.pid.kp * e(i) + I + d;
            const double u = Clamp(u_unsat, s.pid.output_min, s.pid.output_max);
            double I_next = I;
            const double drive = s.pid.ki * e(i);
            switch (s.pid.anti_windup) {
              case AntiWindup::kNone: I_next += T * drive; break;
              case AntiWindup::kClamp:
                if (!((u_unsat > s.pid.output_max && drive > 0.0) ||
                      (u_unsat < s.pid.output_min && drive < 0.0)))
                  I_next += T * drive;
                break;
              case AntiWindup::kBackCalculation:
                I_next += T * (drive + b.tracking_gain * (u - u_unsat));
                break;
            }
            xn[i] = I_next;
            xn[w + i] = e(i);
            xn[2 * w + i] = d;
            xn[3 * w + i] = 1.0;
            xn[4 * w + i] = u;
          }
        }
        const double* hold = (hit ? xn : xd) + 4 * w;
        for (int i = 0; i < w; ++i) y[i] = hold[i];
        break;
      }
      case BlockType::kOnOff: {
        const double off = s.off_threshold < 0.0 ? s.on_threshold : s.off_threshold;
        if (!b.sampled) {  // memoryless three-level relay
          const Eigen::VectorXd u = Inputs(*c, b);
          for (int i = 0; i < w; ++i)
            y[i] = u(i) > s.on_threshold ? s.level : (u(i) < -s.on_threshold ? -s.level : 0.0);
          break;
        }
        if (hit) {
          const Eigen::VectorXd u = Inputs(*c, b);
          for (int i = 0; i < w; ++i) {
            const double mode = xd[i];
            double next = 0.0;
            if (u(i) > s.on_threshold) next = 1.0;
            else if (u(i) < -s.on_threshold) next = -1.0;
            else if (mode > 0.0 && u(i) >= off) next = 1.0;    // hysteresis: stay on
            else if (mode < 0.0 && u(i) <= -off) next = -1.0;
            xn[i] = next;
          }
        }
        const double* mode = hit ? xn : xd;
        for (int i = 0; i < w; ++i) y[i] = mode[i] * s.level;
        break;
      }
      case BlockType::kPwm: {
        // x_d: pulse_end (w), pulse_level (w). The output is pulse_level, switched at the hits
        // and at pulse_end by UpdateDiscrete.
        if (update) {
          for (int i = 0; i < w; ++i) {
            if (xd[i] > -kInfinity && std::abs(c->t - xd[i]) <= kSampleTolerance * b.sample.period)
              xn[w + i] = 0.0;  // pulse ends now
          }
        }
        if (hit) {
          const Eigen::VectorXd u = Inputs(*c, b);
          const double T = b.sample.period;
          for (int i = 0; i < w; ++i) {
            const double duty = std::min(std::abs(u(i)) / s.level, 1.0);
            double on_time = duty * T;
            if (on_time < s.min_on_time || on_time <= 0.0) on_time = 0.0;
            xn[i] = on_time > 0.0 ? c->t + on_time : -kInfinity;
            xn[w + i] = on_time > 0.0 ? (u(i) > 0.0 ? s.level : -s.level) : 0.0;
            // A full-duty pulse ends at the next hit, where the next pulse starts.
            if (on_time >= T * (1.0 - kSampleTolerance)) xn[i] = -kInfinity;
          }
        }
        const double* level = (update ? xn : xd) + w;
        for (int i = 0; i < w; ++i) y[i] = level[i];
        break;
      }
      case BlockType::kPlugin: {
        const Eigen::VectorXd u = Inputs(*c, b);
        PluginStatus(b, b.plugin->CalcOutputs(c->t, xc, u.data(), y), "outputs");
        break;
      }
    }
  }

  void BlockDerivatives(const Context& c, const Block& b, double* xdot) const {
    const BlockSpec& s = b.spec;
    const double* xc = c.x_c.data() + b.xc_offset;
    double* xd = xdot + b.xc_offset;
    const int w = b.width_out;
    switch (s.type) {
      case BlockType::kPid: {
        const Eigen::VectorXd e = Inputs(c, b);
        const double* y = c.y.data() + b.y_offset;
        for (int i = 0; i < w; ++i) {
          const int fi = (b.has_integral ? w : 0) + i;
          double u_unsat = s.pid.kp * e(i);
          if (b.has_integral) u_unsat += xc[i];
          if (b.has_filter) {
            const double tf = s.pid.derivative_time_constant;
            u_unsat += s.pid.kd * (e(i) - xc[fi]) / tf;
            xd[fi] = (e(i) - xc[fi]) / tf;
          }
          if (!b.has_integral) continue;
          const double drive = s.pid.ki * e(i);
          switch (s.pid.anti_windup) {
            case AntiWindup::kNone: xd[i] = drive; break;
            case AntiWindup::kClamp:
              xd[i] = ((u_unsat > s.pid.output_max && drive > 0.0) ||
                       (u_unsat < s.pid.output_min && drive < 0.0))
                          ? 0.0
                          : drive;
              break;
            case AntiWindup::kBackCalculation:
              xd[i] = drive + b.tracking_gain * (y[i] - u_unsat);
              break;
          }
        }
        break;
      }
      case BlockType::kRateLimit: {
        const Eigen::VectorXd u = Inputs(c, b);
        for (int i = 0; i < w; ++i)
          xd[i] = Clamp((u(i) - xc[i]) / s.time_constant, -s.falling_rate, s.rising_rate);
        break;
      }
      case BlockType::kTransferFunction:
      case BlockType::kStateSpace: {
        const Eigen::VectorXd u = Inputs(c, b);
        Eigen::Map<Eigen::VectorXd>(xd, b.nxc) =
            b.A * Eigen::Map<const Eigen::VectorXd>(xc, b.nxc) + b.B * u;
        break;
      }
      case BlockType::kPlugin: {
        const Eigen::VectorXd u = Inputs(c, b);
        PluginStatus(b, b.plugin->CalcDerivatives(c.t, xc, u.data(), xd), "derivatives");
        break;
      }
      default:
        break;
    }
  }

  void EvalOutputs(Context* c, bool update) const {
    c->y.assign(num_y, 0.0);
    for (int bi : order) BlockOutputs(c, blocks[bi], update);
  }

  void WriteCommands(const Context& c, Eigen::VectorXd* out) const {
    if (out->size() != static_cast<Eigen::Index>(command_names.size()))
      out->setZero(static_cast<Eigen::Index>(command_names.size()));
    for (const Command& cmd : commands) {
      double v = Value(c, cmd.source);
      if (cmd.rt >= 0 && c.exo != nullptr && c.exo->size() > 0) v -= (*c.exo)(cmd.rt);  // III-30
      (*out)(cmd.command) = v;
    }
  }

  void WriteDerivatives(const Context& c, Eigen::VectorXd* x_c_dot) const {
    x_c_dot->setZero(xc0.size());
    for (const Block& b : blocks)
      if (b.nxc > 0) BlockDerivatives(c, b, x_c_dot->data());
  }
};

// ---------------------------------------------------------------------------------------------
// Compile

namespace {

class Compiler {
 public:
  using Block = ControlSystem::Impl::Block;
  Compiler(ControlSystem::Impl* impl, Diagnostics* diags) : m_(*impl), diags_(diags) {}

  void Run(const std::vector<ControllerSpec>& controllers);

 private:
  void Error(const SourceLoc& loc, const std::string& field, const std::string& message,
             const std::string& hint = "") {
    diags_->Error(loc, field, message, hint);
  }
  std::string BlockField(const Block& b, const std::string& key) const {
    return key.empty() ? b.field : b.field + "." + key;
  }
  ParsedRef Resolve(int controller, const SignalRef& ref, const std::string& field);
  bool FixedWidth(Block* b);
  void CheckAndRealize(Block* b);
  void BuildElements(Block* b, const std::vector<ControllerSpec>& controllers);
  bool ElementsOf(const ParsedRef& r, const SignalRef& ref, const std::string& field,
                  std::vector<Element>* out);
  void LoadPlugin(Block* b);
  void Order();
  void Layout();
  void Roles(const std::vector<ControllerSpec>& controllers);

  ControlSystem::Impl& m_;
  Diagnostics* diags_;
  std::vector<std::string> controller_names_;
  std::vector<std::map<std::string, int>> block_index_;  // per controller: name -> global index
  std::map<std::string, int> signal_index_, command_index_;
  std::vector<std::set<int>> signals_read_;  // per controller
  bool failed_ = false;
};

ParsedRef Compiler::Resolve(int controller, const SignalRef& ref, const std::string& field) {
  ParsedRef r;
  if (ref.name.empty()) {
    Error(ref.loc, field, "empty signal reference", "name a block or a signal");
    return r;
  }
  std::string base = ref.name, selector;
  const size_t open = ref.name.find('[');
  if (open != std::string::npos) {
    if (ref.name.back() != ']' || ref.name.size() < open + 3) {
      Error(ref.loc, field, "malformed signal reference " + Quote(ref.name),
            "write 'block', 'block[0]' or 'block[output_name]'");
      return r;
    }
    base = ref.name.substr(0, open);
    selector = ref.name.substr(open + 1, ref.name.size() - open - 2);
  }
  r.selector = selector;
  auto own = block_index_[controller].find(base);
  if (own != block_index_[controller].end()) {
    r.block = own->second;
    r.ok = true;
    return r;
  }
  if (base.rfind("control.", 0) == 0) {
    const std::string rest = base.substr(8);
    const size_t dot = rest.find('.');
    if (dot != std::string::npos) {
      const std::string cname = rest.substr(0, dot), bname = rest.substr(dot + 1);
      for (size_t c = 0; c < controller_names_.size(); ++c) {
        if (controller_names_[c] != cname) continue;
        auto it = block_index_[c].find(bname);
        if (it != block_index_[c].end()) {
          r.block = it->second;
          r.ok = true;
          return r;
        }
      }
    }
  }
  auto sig = signal_index_.find(ref.name);
  if (sig != signal_index_.end()) {
    r.signal = sig->second;
    r.ok = true;
    return r;
  }
  if (ref.name == "time") {
    r.time = true;
    r.ok = true;
    return r;
  }
  std::vector<std::string> candidates;
  for (const auto& [name, index] : block_index_[controller]) candidates.push_back(name);
  for (const auto& [name, index] : signal_index_) candidates.push_back(name);
  const std::string guess = ClosestMatch(ref.name, candidates);
  Error(ref.loc, field,
        "unknown signal " + Quote(ref.name) + ": not a block of controller " +
            Quote(controller_names_[controller]) + " nor an available signal",
        guess.empty() ? "signals come from sensors (e.g. 'sensor.<name>.w_x'), 'time' or blocks"
                      : "did you mean '" + guess + "'?");
  return r;
}

// Output widths known without the inputs; false for elementwise blocks.
bool Compiler::FixedWidth(Block* b) {
  const BlockSpec& s = b->spec;
  switch (s.type) {
    case BlockType::kGain:
      if (s.gain.rows() == 1 && s.gain.cols() == 1) return false;
      b->width_out = static_cast<int>(s.gain.rows());
      return true;
    case BlockType::kConstant: b->width_out = static_cast<int>(s.value.size()); return true;
    case BlockType::kFunction:
    case BlockType::kTransferFunction:
    case BlockType::kDiscreteTransferFunction: b->width_out = 1; return true;
    case BlockType::kStateSpace:
    case BlockType::kDiscreteStateSpace: b->width_out = static_cast<int>(s.C.rows()); return true;
    case BlockType::kPlugin:
      b->width_out = b->plugin ? static_cast<int>(b->plugin->output_names().size()) : 0;
      return true;
    default: return false;
  }
}

void Compiler::LoadPlugin(Block* b) {
  std::vector<std::string> tried;
  const std::string path = FindPluginLibrary(b->spec.library, b->spec.LocOf("library").file, &tried);
  if (path.empty()) {
    std::string list;
    for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
    Error(b->spec.LocOf("library"), BlockField(*b, "library"),
          "plugin library " + Quote(b->spec.library) + " not found",
          "looked for " + list + "; set FLEXDYN_PLUGIN_PATH or give a path relative to the model file");
    return;
  }
  std::string error;
  std::shared_ptr<PluginLibrary> lib = PluginLibrary::Open(path, &error);
  if (!lib) {
    Error(b->spec.LocOf("library"), BlockField(*b, "library"), error);
    return;
  }
  b->plugin = PluginInstance::Create(lib, b->spec.parameters, &error);
  if (!b->plugin) Error(b->spec.LocOf("parameters"), BlockField(*b, "parameters"), error);
}

bool Compiler::ElementsOf(const ParsedRef& r, const SignalRef& ref, const std::string& field,
                          std::vector<Element>* out) {
  if (r.time) {
    out->push_back(Element{Element::Kind::kTime, 0, -1});
    return true;
  }
  if (r.signal >= 0) {
    if (!r.selector.empty()) {
      Error(ref.loc, field, "signal " + Quote(ref.name) + " is a scalar; it has no [" + r.selector + "]");
      return false;
    }
    out->push_back(Element{Element::Kind::kSignal, r.signal, -1});
    return true;
  }
  const Block& src = m_.blocks[r.block];
  if (src.width_out < 0) return false;
  if (r.selector.empty()) {
    for (int i = 0; i < src.width_out; ++i)
      out->push_back(Element{Element::Kind::kBlock, src.y_offset + i, -1});
    return true;
  }
  int k = -1;
  if (IsAllDigits(r.selector)) {
    k = std::stoi(r.selector);
  } else if (src.plugin) {
    const auto& names = src.plugin->output_names();
    auto it = std::find(names.begin(), names.end(), r.selector);
    if (it != names.end()) k = static_cast<int>(it - names.begin());
    if (k < 0) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      Error(ref.loc, field, "plugin block " + Quote(src.spec.name) + " has no output " +
                                Quote(r.selector), "its outputs: " + list);
      return false;
    }
  } else {
    Error(ref.loc, field, "output selector [" + r.selector + "] of block " + Quote(src.spec.name) +
                              " is not an index", "write an index from 0, e.g. " + src.spec.name + "[0]");
    return false;
  }
  if (k < 0 || k >= src.width_out) {
    Error(ref.loc, field, "block " + Quote(src.spec.name) + " has " + std::to_string(src.width_out) +
                              " output(s); index " + std::to_string(k) + " is out of range",
          "indices run from 0 to " + std::to_string(src.width_out - 1));
    return false;
  }
  out->push_back(Element{Element::Kind::kBlock, src.y_offset + k, -1});
  return true;
}

void Compiler::CheckAndRealize(Block* b) {
  BlockSpec& s = b->spec;
  const std::string f = b->field;
  auto err = [&](const std::string& key, const std::string& message, const std::string& hint = "") {
    Error(s.LocOf(key), BlockField(*b, key), message, hint);
  };
  const bool sourceless = s.type == BlockType::kConstant || s.type == BlockType::kFunction;
  if (sourceless && !s.inputs.empty()) err("input", std::string(BlockTypeName(s.type)) + " blocks take no input");
  if (!sourceless && s.inputs.empty())
    err("", std::string(BlockTypeName(s.type)) + " block " + Quote(s.name) + " has no input",
        "add 'input: <signal or block>'");
  auto size_str = [](Eigen::Index r, Eigen::Index c) {
    return std::to_string(r) + " x " + std::to_string(c);
  };
  auto check_pid = [&](bool discrete) {
    PidSpec& p = s.pid;
    if (!(p.output_min <= p.output_max)) err("limits", "lower limit exceeds the upper limit");
    if (p.kd != 0.0 && !discrete && !(p.derivative_time_constant > 0.0))
      err("derivative_time_constant",
          "a continuous derivative term needs a filter time constant > 0 (kd s alone is improper)",
          "add 'derivative_time_constant: 0.01 s' (a fraction of the fastest time scale)");
    if (p.derivative_time_constant < 0.0) err("derivative_time_constant", "must not be negative");
    b->tracking_gain = p.tracking_gain >= 0.0 ? p.tracking_gain : (p.kp != 0.0 ? std::abs(p.ki / p.kp) : 1.0);
    if (p.tracking_gain < 0.0 && p.kp != 0.0 && p.ki == 0.0) b->tracking_gain = 1.0;
    b->feedthrough = p.kp != 0.0 || p.kd != 0.0;
    b->has_integral = p.ki != 0.0 || p.integral0 != 0.0 || discrete;
    b->has_filter = p.kd != 0.0 && !discrete;
  };
  auto check_sampled = [&](bool required) {
    if (s.sample_period > 0.0) {
      b->sampled = true;
      b->sample = SampleTime{s.sample_period, s.sample_offset};
      if (s.sample_offset < 0.0) err("offset", "sample offset must not be negative");
    } else if (required || s.sample_period < 0.0) {
      err("sample_period", "sample period must be positive", "give 'sample_period: 0.1 s'");
    }
  };
  switch (s.type) {
    case BlockType::kGain:
      if (s.gain.size() == 0) err("gain", "empty gain");
      else if (!(s.gain.rows() == 1 && s.gain.cols() == 1) && b->width_in != s.gain.cols())
        err("gain", "gain matrix is " + size_str(s.gain.rows(), s.gain.cols()) + " but the input is " +
                        std::to_string(b->width_in) + " wide",
            "give a matrix with " + std::to_string(b->width_in) + " columns");
      b->A = s.gain;
      break;
    case BlockType::kSum: {
      if (s.signs.empty()) s.signs.assign(s.inputs.size(), 1.0);
      if (s.signs.size() != s.inputs.size())
        err("signs", std::to_string(s.signs.size()) + " signs for " + std::to_string(s.inputs.size()) +
                         " inputs", "give one sign per input, e.g. \"+-\"");
      for (size_t i = 1; i < b->ref_widths.size(); ++i)
        if (b->ref_widths[i] != b->ref_widths[0])
          err("input", "sum inputs have different widths (" + std::to_string(b->ref_widths[0]) +
                           " and " + std::to_string(b->ref_widths[i]) + ")",
              "select elements with block[k] so that all inputs are equally wide");
      break;
    }
    case BlockType::kConstant:
      if (s.value.size() == 0) err("value", "constant has no value");
      b->feedthrough = false;
      break;
    case BlockType::kFunction:
      b->feedthrough = false;
      try {
        b->function = LoadFunction(s.function);
      } catch (const std::exception& e) {
        err("function", e.what());
      }
      break;
    case BlockType::kPid: check_pid(false); break;
    case BlockType::kDiscretePid:
      check_pid(true);
      check_sampled(true);
      break;
    case BlockType::kSaturation:
    case BlockType::kDeadband:
      if (!(s.lower <= s.upper))
        err(s.type == BlockType::kSaturation ? "limits" : "band", "lower limit exceeds the upper limit");
      break;
    case BlockType::kRateLimit:
      b->feedthrough = false;
      if (!(s.rising_rate > 0.0)) err("rising", "rising rate limit must be positive");
      if (!(s.falling_rate > 0.0)) err("falling", "falling rate limit must be positive");
      if (!(s.time_constant > 0.0)) err("time_constant", "tracking time constant must be positive");
      break;
    case BlockType::kTransferFunction:
    case BlockType::kDiscreteTransferFunction: {
      const bool discrete = s.type == BlockType::kDiscreteTransferFunction;
      if (discrete) check_sampled(true);
      if (b->width_in != 1)
        err("input", "a transfer function has one input; this one is " + std::to_string(b->width_in) + " wide",
            "select one element with block[k]");
      // Trim leading zeros of the decreasing-power lists, then give the increasing-power
      // coefficients to the CR-144020 eqs. III-64..III-68 realization.
      auto trim = [](std::vector<double> v) {
        size_t k = 0;
        while (k < v.size() && v[k] == 0.0) ++k;
        return std::vector<double>(v.begin() + static_cast<long>(k), v.end());
      };
      const std::vector<double> num = trim(s.numerator), den = trim(s.denominator);
      if (den.empty()) {
        err("denominator", "denominator is zero");
        break;
      }
      if (num.size() > den.size()) {
        err("numerator",
            "improper transfer function: numerator degree " + std::to_string(num.size() - 1) +
                " exceeds denominator degree " + std::to_string(den.size() - 1),
            "a block must be proper (degree of P <= degree of Q); add fast poles to Q");
        break;
      }
      const int n = static_cast<int>(den.size()) - 1;
      if (n == 0) {
        b->A.resize(0, 0);
        b->B.resize(0, 1);
        b->C.resize(1, 0);
        b->D = Eigen::MatrixXd::Constant(1, 1, num.empty() ? 0.0 : num[0] / den[0]);
      } else {
        std::vector<double> num_inc(num.rbegin(), num.rend()), den_inc(den.rbegin(), den.rend());
        if (num_inc.empty()) num_inc.push_back(0.0);
        const linear::StateSpace ss = linear::RealizePolynomialTransferFunction(num_inc, den_inc);
        b->A = ss.A;
        b->B = ss.B;
        b->C = ss.C;
        b->D = ss.D;
      }
      b->x0 = Eigen::VectorXd::Zero(n);
      b->feedthrough = b->D(0, 0) != 0.0;
      break;
    }
    case BlockType::kStateSpace:
    case BlockType::kDiscreteStateSpace: {
      if (s.type == BlockType::kDiscreteStateSpace) check_sampled(true);
      const Eigen::Index n = s.A.rows(), p = s.C.rows();
      const Eigen::Index m = s.B.cols();
      bool ok = true;
      if (s.A.cols() != n) { err("A", "A must be square, it is " + size_str(n, s.A.cols())); ok = false; }
      if (s.B.rows() != n) { err("B", "B has " + std::to_string(s.B.rows()) + " rows, A has " + std::to_string(n)); ok = false; }
      if (s.C.cols() != n) { err("C", "C has " + std::to_string(s.C.cols()) + " columns, A has " + std::to_string(n) + " rows"); ok = false; }
      if (p == 0) { err("C", "C has no rows (the block has no output)"); ok = false; }
      if (m != b->width_in) {
        err("B", "B has " + std::to_string(m) + " columns but the input is " + std::to_string(b->width_in) + " wide");
        ok = false;
      }
      Eigen::MatrixXd D = s.D.size() == 0 ? Eigen::MatrixXd::Zero(p, m) : s.D;
      if (D.rows() != p || D.cols() != m) {
        err("D", "D is " + size_str(D.rows(), D.cols()) + ", expected " + size_str(p, m) + " (C rows x B columns)");
        ok = false;
      }
      Eigen::VectorXd x0 = s.x0.size() == 0 ? Eigen::VectorXd::Zero(n) : s.x0;
      if (x0.size() != n) { err("x0", "x0 has " + std::to_string(x0.size()) + " values, expected " + std::to_string(n)); ok = false; }
      if (!ok) break;
      b->A = s.A;
      b->B = s.B;
      b->C = s.C;
      b->D = D;
      b->x0 = x0;
      b->feedthrough = !D.isZero(0.0);
      break;
    }
    case BlockType::kOnOff: {
      if (!(s.on_threshold >= 0.0)) err("on_threshold", "on threshold must not be negative");
      const double off = s.off_threshold < 0.0 ? s.on_threshold : s.off_threshold;
      if (off > s.on_threshold) err("off_threshold", "off threshold exceeds the on threshold",
                                    "hysteresis needs off_threshold <= on_threshold");
      check_sampled(false);
      if (off < s.on_threshold && !b->sampled)
        err("off_threshold", "an on_off block with hysteresis (off_threshold < on_threshold) needs a sample period",
            "give 'sample_period:' (the logic's cycle time), or off_threshold = on_threshold");
      break;
    }
    case BlockType::kPwm:
      check_sampled(true);
      if (!(s.level > 0.0)) err("level", "pwm level must be positive");
      if (s.min_on_time < 0.0) err("min_on_time", "minimum on-time must not be negative");
      break;
    case BlockType::kPlugin:
      if (b->plugin) b->feedthrough = b->plugin->direct_feedthrough();
      break;
  }
}

void Compiler::Order() {
  const int nb = static_cast<int>(m_.blocks.size());
  std::vector<std::vector<int>> users(nb);
  std::vector<int> indegree(nb, 0);
  std::vector<int> slot_block(m_.num_y, -1);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < m_.blocks[i].width_out; ++k) slot_block[m_.blocks[i].y_offset + k] = i;
  for (int i = 0; i < nb; ++i) {
    if (!m_.blocks[i].feedthrough) continue;
    std::set<int> deps;
    for (const Element& e : m_.blocks[i].in)
      if (e.kind == Element::Kind::kBlock) deps.insert(slot_block[e.index]);
    for (int d : deps) {
      users[d].push_back(i);
      ++indegree[i];
    }
  }
  std::vector<int> ready;
  for (int i = nb - 1; i >= 0; --i)
    if (indegree[i] == 0) ready.push_back(i);
  while (!ready.empty()) {
    const int i = ready.back();
    ready.pop_back();
    m_.order.push_back(i);
    for (int u : users[i])
      if (--indegree[u] == 0) ready.push_back(u);
  }
  if (static_cast<int>(m_.order.size()) == nb) return;
  // Find one cycle among the remaining blocks for the message: walk back along feedthrough
  // inputs that are themselves unresolved until a block repeats.
  int start = -1;
  for (int i = 0; i < nb; ++i)
    if (indegree[i] > 0) { start = i; break; }
  std::vector<int> path;
  std::map<int, size_t> seen;
  int cur = start;
  while (!seen.count(cur)) {
    seen[cur] = path.size();
    path.push_back(cur);
    int next = -1;
    for (const Element& e : m_.blocks[cur].in)
      if (e.kind == Element::Kind::kBlock && indegree[slot_block[e.index]] > 0) {
        next = slot_block[e.index];
        break;
      }
    if (next < 0) break;
    cur = next;
  }
  std::vector<int> cycle(path.begin() + static_cast<long>(seen.count(cur) ? seen[cur] : 0), path.end());
  std::reverse(cycle.begin(), cycle.end());  // data-flow order
  std::string text;
  for (int i : cycle) text += m_.blocks[i].spec.name + " -> ";
  text += m_.blocks[cycle.front()].spec.name;
  const Block& first = m_.blocks[cycle.front()];
  Error(first.spec.loc, first.field,
        "algebraic loop: " + text + " (every block in the loop has direct feedthrough)",
        "break the loop with a block that has a state and no feedthrough (rate_limit, a strictly "
        "proper transfer_function, state_space with D = 0, a PID with kp = kd = 0)");
  failed_ = true;
}

void Compiler::Layout() {
  int xc = 0, xd = 0;
  std::set<std::pair<double, double>> samples;
  for (Block& b : m_.blocks) {
    const BlockSpec& s = b.spec;
    const int w = b.width_out;
    auto name = [&](const std::string& suffix, int k, int width) {
      return b.full_name + "." + suffix + (width > 1 ? "[" + std::to_string(k) + "]" : "");
    };
    std::vector<std::string> cn, dn;
    std::vector<double> c0, d0;
    switch (s.type) {
      case BlockType::kPid:
        if (b.has_integral)
          for (int i = 0; i < w; ++i) { cn.push_back(name("integral", i, w)); c0.push_back(s.pid.integral0); }
        if (b.has_filter)
          for (int i = 0; i < w; ++i) { cn.push_back(name("filter", i, w)); c0.push_back(0.0); }
        break;
      case BlockType::kRateLimit:
        for (int i = 0; i < w; ++i) { cn.push_back(name("y", i, w)); c0.push_back(s.initial_output); }
        break;
      case BlockType::kTransferFunction:
      case BlockType::kStateSpace:
        for (int i = 0; i < b.A.rows(); ++i) {
          cn.push_back(b.full_name + ".x" + std::to_string(i + 1));
          c0.push_back(b.x0(i));
        }
        break;
      case BlockType::kDiscreteTransferFunction:
      case BlockType::kDiscreteStateSpace:
        for (int i = 0; i < b.A.rows(); ++i) {
          dn.push_back(b.full_name + ".xk" + std::to_string(i + 1));
          d0.push_back(b.x0(i));
        }
        for (int i = 0; i < w; ++i) {
          dn.push_back(b.full_name + ".hold" + std::to_string(i + 1));
          const double y0 = b.A.rows() > 0 ? (b.C.row(i) * b.x0)(0) : 0.0;
          d0.push_back(y0);
        }
        break;
      case BlockType::kDiscretePid:
        for (const char* part : {"integral", "e_prev", "d_prev", "started", "hold"})
          for (int i = 0; i < w; ++i) {
            dn.push_back(name(part, i, w));
            d0.push_back(std::string(part) == "integral"
                             ? s.pid.integral0
                             : (std::string(part) == "hold"
                                    ? std::min(std::max(s.pid.integral0, s.pid.output_min), s.pid.output_max)
                                    : 0.0));
          }
        break;
      case BlockType::kOnOff:
        if (b.sampled)
          for (int i = 0; i < w; ++i) { dn.push_back(name("mode", i, w)); d0.push_back(0.0); }
        break;
      case BlockType::kPwm:
        for (int i = 0; i < w; ++i) { dn.push_back(name("pulse_end", i, w)); d0.push_back(-kInfinity); }
        for (int i = 0; i < w; ++i) { dn.push_back(name("pulse_level", i, w)); d0.push_back(0.0); }
        break;
      case BlockType::kPlugin:
        if (b.plugin) {
          const std::vector<double> x0 = b.plugin->InitialState();
          for (size_t i = 0; i < x0.size(); ++i) {
            cn.push_back(b.full_name + "." + b.plugin->state_names()[i]);
            c0.push_back(x0[i]);
          }
        }
        break;
      default:
        break;
    }
    b.xc_offset = xc;
    b.nxc = static_cast<int>(cn.size());
    b.xd_offset = xd;
    b.nxd = static_cast<int>(dn.size());
    xc += b.nxc;
    xd += b.nxd;
    m_.xc_names.insert(m_.xc_names.end(), cn.begin(), cn.end());
    m_.xd_names.insert(m_.xd_names.end(), dn.begin(), dn.end());
    m_.xc0.conservativeResize(xc);
    m_.xd0.conservativeResize(xd);
    for (int i = 0; i < b.nxc; ++i) m_.xc0(b.xc_offset + i) = c0[i];
    for (int i = 0; i < b.nxd; ++i) m_.xd0(b.xd_offset + i) = d0[i];
    if (b.sampled) {
      if (samples.insert({b.sample.period, b.sample.offset}).second) m_.sample_times.push_back(b.sample);
    }
    if (s.type == BlockType::kPwm) m_.pwm_blocks.push_back(static_cast<int>(&b - m_.blocks.data()));
    for (int i = 0; i < w; ++i)
      m_.y_names.push_back(b.full_name + (w > 1 ? "[" + std::to_string(i) + "]" : ""));
  }
}

void Compiler::Roles(const std::vector<ControllerSpec>& controllers) {
  for (size_t c = 0; c < controllers.size(); ++c) {
    const ControllerSpec& spec = controllers[c];
    ControllerRoles roles;
    roles.controller = spec.name;
    const std::string field = "controllers[" + spec.name + "].roles";
    std::set<int> written;
    for (const auto& cmd : m_.commands)
      if (cmd.controller == static_cast<int>(c)) written.insert(cmd.command);
    if (!spec.roles.declared) {
      for (int s : signals_read_[c])
        if (m_.signal_names[s] != "time") roles.sensor_signals.push_back(s);
      roles.control_outputs.assign(written.begin(), written.end());
    } else {
      const ControllerRolesSpec& r = spec.roles;
      for (const std::string& name : r.sensor_signals) {
        auto it = signal_index_.find(name);
        if (it == signal_index_.end()) {
          Error(r.loc, field + ".sensor_signals", "unknown signal " + Quote(name),
                "X_ss entries are available sensor signal names");
          continue;
        }
        if (!signals_read_[c].count(it->second))
          diags_->Warning(r.loc, field + ".sensor_signals",
                          "sensor signal " + Quote(name) + " is not read by controller " + Quote(spec.name));
        roles.sensor_signals.push_back(it->second);
      }
      for (const std::string& name : r.control_outputs) {
        auto it = command_index_.find(name);
        if (it == command_index_.end() || !written.count(it->second)) {
          Error(r.loc, field + ".control_outputs",
                "control output " + Quote(name) + " is not a command written by controller " + Quote(spec.name),
                "B entries are names under 'outputs:'");
          continue;
        }
        roles.control_outputs.push_back(it->second);
      }
      for (const std::string& name : r.plant_inputs) {
        auto it = command_index_.find(name);
        if (it == command_index_.end() || !written.count(it->second)) {
          Error(r.loc, field + ".plant_inputs",
                "plant input " + Quote(name) + " is not a command written by controller " + Quote(spec.name),
                "R_T entries name commands under 'outputs:' at which an external input is injected");
          continue;
        }
        roles.plant_inputs.push_back(static_cast<int>(m_.exo_names.size()));
        m_.exo_names.push_back("R_T:" + name);
        for (auto& cmd : m_.commands)
          if (cmd.command == it->second) cmd.rt = roles.plant_inputs.back();
      }
      for (const std::string& name : r.sensor_noise) {
        auto it = signal_index_.find(name);
        if (it == signal_index_.end() || !signals_read_[c].count(it->second)) {
          Error(r.loc, field + ".sensor_noise",
                "sensor-noise entry " + Quote(name) + " is not a signal read by controller " + Quote(spec.name),
                "R_s entries name sensor signals the controller reads");
          continue;
        }
        const int exo = static_cast<int>(m_.exo_names.size());
        roles.sensor_noise.push_back(exo);
        m_.exo_names.push_back("R_s:" + name);
        for (Block& b : m_.blocks)
          if (b.controller == static_cast<int>(c))
            for (Element& e : b.in)
              if (e.kind == Element::Kind::kSignal && e.index == it->second) e.noise = exo;
        for (auto& cmd : m_.commands)
          if (cmd.controller == static_cast<int>(c) && cmd.source.kind == Element::Kind::kSignal &&
              cmd.source.index == it->second)
            cmd.source.noise = exo;
      }
    }
    m_.roles.push_back(roles);
  }
}

void Compiler::Run(const std::vector<ControllerSpec>& controllers) {
  const int errors_before = diags_->num_errors();
  for (size_t i = 0; i < m_.signal_names.size(); ++i) signal_index_[m_.signal_names[i]] = static_cast<int>(i);
  for (size_t i = 0; i < m_.command_names.size(); ++i) command_index_[m_.command_names[i]] = static_cast<int>(i);
  block_index_.resize(controllers.size());
  signals_read_.resize(controllers.size());

  // Blocks and names.
  std::set<std::string> controller_seen;
  for (size_t c = 0; c < controllers.size(); ++c) {
    const ControllerSpec& spec = controllers[c];
    controller_names_.push_back(spec.name);
    if (!controller_seen.insert(spec.name).second)
      Error(spec.loc, "controllers[" + spec.name + "]", "duplicate controller name " + Quote(spec.name));
    for (const BlockSpec& bs : spec.blocks) {
      Block b;
      b.spec = bs;
      b.controller = static_cast<int>(c);
      b.field = "controllers[" + spec.name + "].blocks[" + bs.name + "]";
      b.full_name = "control." + spec.name + "." + bs.name;
      if (block_index_[c].count(bs.name)) {
        Error(bs.loc, b.field, "duplicate block name " + Quote(bs.name) + " in controller " + Quote(spec.name));
        continue;
      }
      block_index_[c][bs.name] = static_cast<int>(m_.blocks.size());
      m_.blocks.push_back(std::move(b));
    }
  }
  // Plugins first: their output widths are needed for the references.
  for (Block& b : m_.blocks)
    if (b.spec.type == BlockType::kPlugin) LoadPlugin(&b);

  // References and plugin port order.
  for (Block& b : m_.blocks) {
    std::vector<SignalRef> refs = b.spec.inputs;
    if (b.spec.type == BlockType::kPlugin && b.plugin) {
      const auto& ports = b.plugin->input_names();
      std::vector<SignalRef> ordered(ports.size());
      std::vector<bool> given(ports.size(), false);
      for (const SignalRef& r : refs) {
        auto it = std::find(ports.begin(), ports.end(), r.port);
        if (it == ports.end()) {
          std::string list;
          for (const std::string& p : ports) list += (list.empty() ? "" : ", ") + p;
          Error(r.loc, BlockField(b, "input." + r.port),
                "plugin " + Quote(b.spec.library) + " has no input " + Quote(r.port), "its inputs: " + list);
          continue;
        }
        ordered[it - ports.begin()] = r;
        given[it - ports.begin()] = true;
      }
      for (size_t p = 0; p < ports.size(); ++p)
        if (!given[p])
          Error(b.spec.LocOf("input"), BlockField(b, "input"),
                "plugin input " + Quote(ports[p]) + " is not connected",
                "add '" + ports[p] + ": <signal>' under 'input:'");
      refs = ordered;
      b.spec.inputs = ordered;
    }
    for (size_t i = 0; i < refs.size(); ++i) {
      const std::string field = BlockField(b, "input" + (refs[i].port.empty() ? "[" + std::to_string(i) + "]" : "." + refs[i].port));
      b.refs.push_back(refs[i].name.empty() ? ParsedRef{} : Resolve(b.controller, refs[i], field));
      if (b.refs.back().signal >= 0) signals_read_[b.controller].insert(b.refs.back().signal);
    }
  }
  if (diags_->num_errors() != errors_before) return;

  // Widths: fixed ones, then elementwise blocks by fixed-point iteration.
  for (Block& b : m_.blocks) FixedWidth(&b);
  auto ref_width = [&](const ParsedRef& r) {
    if (r.signal >= 0 || r.time || !r.selector.empty()) return 1;
    return m_.blocks[r.block].width_out;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (Block& b : m_.blocks) {
      if (b.width_out >= 0) continue;
      // Elementwise blocks are as wide as their input; a sum as any one of its inputs (all
      // must agree, checked later), so one known input suffices.
      int total = 0, first = -1;
      bool known = true;
      for (const ParsedRef& r : b.refs) {
        const int w = ref_width(r);
        if (w < 0) {
          known = false;
          continue;
        }
        total += w;
        if (first < 0) first = w;
      }
      if (b.spec.type == BlockType::kSum && first >= 0) {
        b.width_out = first;
      } else if (!known) {
        continue;
      } else {
        b.width_out = total;
      }
      changed = true;
    }
  }
  for (Block& b : m_.blocks) {
    if (b.width_out < 0) {
      Error(b.spec.loc, b.field, "cannot determine the width of block " + Quote(b.spec.name) +
                                     " (a loop of elementwise blocks)",
            "put a block with a known width (gain matrix, transfer_function, state_space) in the loop");
      b.width_out = 0;
    }
  }
  if (diags_->num_errors() != errors_before) return;
  for (Block& b : m_.blocks) {
    b.y_offset = m_.num_y;
    m_.num_y += b.width_out;
  }
  // Input elements and per-type checks.
  for (Block& b : m_.blocks) {
    for (size_t i = 0; i < b.refs.size(); ++i) {
      const size_t before = b.in.size();
      ElementsOf(b.refs[i], b.spec.inputs[i], BlockField(b, "input"), &b.in);
      b.ref_widths.push_back(static_cast<int>(b.in.size() - before));
      if (b.spec.type == BlockType::kPlugin && b.in.size() - before != 1)
        Error(b.spec.inputs[i].loc, BlockField(b, "input." + b.spec.inputs[i].port),
              "plugin input " + Quote(b.spec.inputs[i].port) + " must be one scalar signal, got " +
                  std::to_string(b.in.size() - before), "select one element with block[k]");
    }
    b.width_in = static_cast<int>(b.in.size());
    CheckAndRealize(&b);
  }
  // Commands.
  std::map<int, SourceLoc> command_loc;
  for (size_t c = 0; c < controllers.size(); ++c) {
    for (const CommandOutputSpec& out : controllers[c].outputs) {
      const std::string field = "controllers[" + controllers[c].name + "].outputs." + out.command;
      auto it = command_index_.find(out.command);
      if (it == command_index_.end()) {
        std::vector<std::string> names(m_.command_names);
        const std::string guess = ClosestMatch(out.command, names);
        Error(out.loc, field, "unknown command " + Quote(out.command),
              guess.empty() ? "commands are wheel torques ('wheel.<name>.torque'), load components "
                              "('load.<name>.force_x'), commanded coordinates "
                              "('hinge.<name>.theta3.rate') and thermal deformations "
                              "('thermal.<body>.xi1')"
                            : "did you mean '" + guess + "'?");
        continue;
      }
      if (command_loc.count(it->second)) {
        Error(out.loc, field, "command " + Quote(out.command) + " is already written (line " +
                                  std::to_string(command_loc[it->second].line) + ")",
              "each command has one source; add a sum block to combine laws");
        continue;
      }
      command_loc[it->second] = out.loc;
      const ParsedRef r = Resolve(static_cast<int>(c), out.source, field);
      if (!r.ok) continue;
      if (r.signal >= 0) signals_read_[c].insert(r.signal);
      std::vector<Element> elements;
      if (!ElementsOf(r, out.source, field, &elements)) continue;
      if (elements.size() != 1) {
        Error(out.source.loc, field, "command " + Quote(out.command) + " needs one scalar, " +
                                         Quote(out.source.name) + " has " + std::to_string(elements.size()),
              "select one element with " + out.source.name + "[k]");
        continue;
      }
      m_.commands.push_back({it->second, elements[0], -1, static_cast<int>(c)});
    }
  }
  if (diags_->num_errors() != errors_before) return;
  Order();
  if (failed_) return;
  Layout();
  Roles(controllers);
  std::set<int> used;
  for (const std::set<int>& s : signals_read_) used.insert(s.begin(), s.end());
  m_.used_signals.assign(used.begin(), used.end());
  std::set<int> driven;
  for (const auto& cmd : m_.commands) driven.insert(cmd.command);
  m_.driven_commands.assign(driven.begin(), driven.end());
}

}  // namespace

// ---------------------------------------------------------------------------------------------

ControlSystem::ControlSystem(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ControlSystem::~ControlSystem() = default;

std::shared_ptr<const ControlSystem> ControlSystem::Compile(
    const std::vector<ControllerSpec>& controllers, const std::vector<std::string>& signal_names,
    const std::vector<std::string>& command_names, Diagnostics* diagnostics) {
  auto impl = std::make_unique<Impl>();
  impl->signal_names = signal_names;
  impl->command_names = command_names;
  const int before = diagnostics->num_errors();
  Compiler compiler(impl.get(), diagnostics);
  compiler.Run(controllers);
  if (diagnostics->num_errors() != before) return nullptr;
  return std::shared_ptr<const ControlSystem>(new ControlSystem(std::move(impl)));
}

const std::vector<std::string>& ControlSystem::signal_names() const { return impl_->signal_names; }
const std::vector<int>& ControlSystem::used_signals() const { return impl_->used_signals; }
const std::vector<std::string>& ControlSystem::command_names() const { return impl_->command_names; }
const std::vector<int>& ControlSystem::driven_commands() const { return impl_->driven_commands; }
int ControlSystem::num_continuous_states() const { return static_cast<int>(impl_->xc0.size()); }
const std::vector<std::string>& ControlSystem::continuous_state_names() const { return impl_->xc_names; }
Eigen::VectorXd ControlSystem::InitialContinuousState() const { return impl_->xc0; }
int ControlSystem::num_discrete_states() const { return static_cast<int>(impl_->xd0.size()); }
const std::vector<std::string>& ControlSystem::discrete_state_names() const { return impl_->xd_names; }
Eigen::VectorXd ControlSystem::InitialDiscreteState() const { return impl_->xd0; }
const std::vector<SampleTime>& ControlSystem::sample_times() const { return impl_->sample_times; }
const std::vector<std::string>& ControlSystem::exogenous_input_names() const { return impl_->exo_names; }
const std::vector<ControllerRoles>& ControlSystem::roles() const { return impl_->roles; }
const std::vector<std::string>& ControlSystem::block_output_names() const { return impl_->y_names; }

bool ControlSystem::HasSampleHit(double t) const {
  for (const SampleTime& st : impl_->sample_times)
    if (SampleHit(st, t)) return true;
  return false;
}

double ControlSystem::NextSampleTime(double t) const {
  double next = kInfinity;
  for (const SampleTime& st : impl_->sample_times) next = std::min(next, NextHit(st, t));
  return next;
}

double ControlSystem::NextEventTime(double t, const Eigen::VectorXd& x_d) const {
  double next = NextSampleTime(t);
  for (int bi : impl_->pwm_blocks) {
    const Impl::Block& b = impl_->blocks[bi];
    for (int i = 0; i < b.width_out; ++i) {
      const double end = x_d(b.xd_offset + i);
      if (end > t + kSampleTolerance * b.sample.period) next = std::min(next, end);
    }
  }
  return next;
}

void ControlSystem::CalcOutputs(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                                const Eigen::VectorXd& signals, Eigen::VectorXd* commands,
                                const Eigen::VectorXd* exogenous,
                                Eigen::VectorXd* block_outputs) const {
  impl_->CheckSizes(x_c, x_d, signals, exogenous);
  Impl::Context c{t, x_c, x_d, signals, exogenous, {}};
  impl_->EvalOutputs(&c, false);
  impl_->WriteCommands(c, commands);
  if (block_outputs != nullptr)
    *block_outputs = Eigen::Map<const Eigen::VectorXd>(c.y.data(), static_cast<Eigen::Index>(c.y.size()));
}

void ControlSystem::CalcDerivatives(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                                    const Eigen::VectorXd& signals, Eigen::VectorXd* x_c_dot,
                                    const Eigen::VectorXd* exogenous) const {
  impl_->CheckSizes(x_c, x_d, signals, exogenous);
  Impl::Context c{t, x_c, x_d, signals, exogenous, {}};
  impl_->EvalOutputs(&c, false);
  impl_->WriteDerivatives(c, x_c_dot);
}

void ControlSystem::CalcOutputsAndDerivatives(double t, const Eigen::VectorXd& x_c,
                                              const Eigen::VectorXd& x_d,
                                              const Eigen::VectorXd& signals,
                                              Eigen::VectorXd* commands, Eigen::VectorXd* x_c_dot,
                                              const Eigen::VectorXd* exogenous) const {
  impl_->CheckSizes(x_c, x_d, signals, exogenous);
  Impl::Context c{t, x_c, x_d, signals, exogenous, {}};
  impl_->EvalOutputs(&c, false);
  impl_->WriteCommands(c, commands);
  impl_->WriteDerivatives(c, x_c_dot);
}

void ControlSystem::UpdateDiscrete(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                                   const Eigen::VectorXd& signals, Eigen::VectorXd* x_d_next,
                                   const Eigen::VectorXd* exogenous) const {
  impl_->CheckSizes(x_c, x_d, signals, exogenous);
  *x_d_next = x_d;
  Impl::Context c{t, x_c, x_d, signals, exogenous, {}};
  c.x_d_next = x_d_next;
  impl_->EvalOutputs(&c, true);
}

}  // namespace flexdyn::control
