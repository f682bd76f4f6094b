#include "cli/command.h"

#include "core/deadline.h"
#include "core/errors.h"
#include "core/limits.h"
#include "sdomain_version.h"

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <new>
#include <sstream>

#include <sys/time.h>
#include <unistd.h>

namespace sdomain::cli {

std::string invocation::value(const std::string& opt, const std::string& fallback) const {
    auto it = values.find(opt);
    return it == values.end() || it->second.empty() ? fallback : it->second.back();
}

const std::vector<std::string>& invocation::all(const std::string& opt) const {
    static const std::vector<std::string> none;
    auto it = values.find(opt);
    return it == values.end() ? none : it->second;
}

namespace {

std::map<std::string, command_spec>& registry() {
    static std::map<std::string, command_spec> r;
    return r;
}

const std::vector<option_spec>& global_options() {
    static const std::vector<option_spec> g = {
        {"format", "FMT", "output format: text (default), json, latex, markdown (csv for sampled data)"},
        {"steps", "", "include the derivation the way the course teaches it (--steps=proof adds the engine's certificates: Sturm chains, gcds, cell decompositions)"},
        {"standalone", "", "with --format latex: a whole document that compiles with pdflatex (article, T1 fontenc, lmodern, amsmath, amssymb, array, longtable, graphicx, geometry)"},
        {"assume", "COND", "an assumption such as \"K>0\" or \"0<zeta<1\", quoted (unquoted, the shell reads > as a redirect); repeatable", true},
        {"verify", "", "re-check the answer numerically and report it"},
        {"timeout", "SECONDS", "give up after this long (default 60; 0 = no limit), exit 3"},
        {"limit", "NAME=N", "raise a size limit: degree (200), exponent (1000), input (100000 characters), nesting (200), number_bits (10^6), parameters (64)", true},
        {"help", "", "show this help"},
    };
    return g;
}

/// The one option with a short form, -o FILE (plot's output file); --o is accepted too.
const char* const short_option = "o";

std::string option_line(const option_spec& o) {
    // the one short option is listed as it is typed: -o FILE (plot)
    std::string dashes = o.name == short_option ? "-" : "--";
    std::string left = "  " + dashes + o.name + (o.metavar.empty() ? "" : " " + o.metavar);
    if (left.size() < 24) left += std::string(24 - left.size(), ' ');
    else left += "  ";
    return left + o.help + "\n";
}

std::string main_help() {
    std::ostringstream os;
    os << "sdomain " << SDOMAIN_VERSION
       << " - exact s-domain analysis for classical control\n\n"
          "usage: sdomain COMMAND [options] ARG...   (an ARG of - reads it from stdin)\n\n"
          "commands:\n";
    for (const auto& [name, c] : registry()) {
        std::string left = "  " + name;
        if (left.size() < 14) left += std::string(14 - left.size(), ' ');
        os << left << c.summary << "\n";
    }
    os << "\noptions on every command:\n";
    for (const auto& o : global_options()) os << option_line(o);
    os << "\nexit status: 0 done, 2 bad input, 3 valid but unsupported or over a limit, 1 internal error\n"
          "`sdomain COMMAND --help` shows a command's own options.\n";
    return os.str();
}

std::string command_help(const command_spec& c) {
    std::ostringstream os;
    os << "usage: sdomain " << c.usage << " [options]\n\n" << c.summary << "\n";
    if (!c.details.empty()) os << "\n" << c.details << "\n";
    if (!c.options.empty()) {
        os << "\noptions:\n";
        for (const auto& o : c.options) os << option_line(o);
    }
    os << "\noptions on every command:\n";
    for (const auto& o : global_options()) os << option_line(o);
    return os.str();
}

std::string read_stdin() {
    std::string data((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    while (!data.empty() && (data.back() == '\n' || data.back() == '\r')) data.pop_back();
    return data;
}

double parse_timeout(const std::string& v) {
    char* end = nullptr;
    double t = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !(t >= 0) || t > 86400)
        throw input_error("--timeout needs a number of seconds between 0 and 86400, not '" + v + "'");
    return t;
}

// The hard time limit of the CLI executable: SIGALRM ends the process with exit status 3
// and one error line. Only async-signal-safe calls in the handler.
void on_alarm(int) {
    static const char msg[] = "error: time limit exceeded (raise it with --timeout SECONDS, 0 for none)\n";
    ssize_t n = ::write(2, msg, sizeof msg - 1);
    (void)n;
    ::_exit(3);
}

bool hard_time_limit = false;

} // namespace

void enable_hard_time_limit() { hard_time_limit = true; }

void arm_timeout(double seconds) {
    if (!hard_time_limit) return;
    struct itimerval it {};
    if (seconds > 0) {
        // The cooperative deadline (core::check_deadline) ends the command at `seconds`;
        // the alarm is the backstop for a single long GiNaC operation, a little later.
        seconds += hard_limit_grace;
        std::signal(SIGALRM, on_alarm);
        it.it_value.tv_sec = static_cast<long>(seconds);
        it.it_value.tv_usec = static_cast<long>((seconds - static_cast<long>(seconds)) * 1e6);
    }
    ::setitimer(ITIMER_REAL, &it, nullptr);
}

namespace {

const option_spec* find_option(const std::vector<option_spec>& list, const std::string& name) {
    for (const auto& o : list)
        if (o.name == name) return &o;
    return nullptr;
}

int dispatch(const std::vector<std::string>& argv, std::ostream& out) {
    if (argv.empty()) {
        out << main_help();
        return 0;
    }
    const std::string& first = argv[0];
    if (first == "--help" || first == "-h" || first == "help") {
        if (argv.size() > 1 && registry().count(argv[1])) out << command_help(registry().at(argv[1]));
        else out << main_help();
        return 0;
    }
    if (first == "--version" || first == "-V") {
        out << "sdomain " << SDOMAIN_VERSION << "\n";
        return 0;
    }
    auto it = registry().find(first);
    if (it == registry().end()) {
        if (!first.empty() && first[0] == '-')
            throw input_error("a command comes first: sdomain COMMAND [options] ARG... (see sdomain --help)");
        throw input_error("unknown command '" + first + "' (see sdomain --help)");
    }
    const command_spec& cmd = it->second;
    invocation inv;
    inv.command = &cmd;
    inv.os = &out;
    bool stdin_used = false;
    for (size_t i = 1; i < argv.size(); ++i) {
        std::string a = argv[i];
        if (a == std::string("-") + short_option && find_option(cmd.options, short_option))
            a = std::string("--") + short_option; // the one short option (plot -o FILE)
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            std::string name = a.substr(2), val;
            bool inline_value = false;
            if (auto eq = name.find('='); eq != std::string::npos) {
                val = name.substr(eq + 1);
                name = name.substr(0, eq);
                inline_value = true;
            }
            if (name == "help") {
                out << command_help(cmd);
                return 0;
            }
            const option_spec* spec = find_option(global_options(), name);
            bool global = spec != nullptr;
            if (!spec) spec = find_option(cmd.options, name);
            if (!spec) throw input_error("unknown option --" + name + " for " + cmd.name + " (see sdomain " + cmd.name + " --help)");
            if (!spec->metavar.empty() && !inline_value) {
                if (i + 1 >= argv.size()) throw input_error("--" + name + " needs a value (" + spec->metavar + ")");
                val = argv[++i];
            } else if (spec->metavar.empty() && inline_value && !(name == "steps" && (val == "proof" || val == "course"))) {
                throw input_error("--" + name + (name == "steps" ? " takes no value or =proof" : " takes no value"));
            }
            if (val == "-" && !spec->metavar.empty()) {
                if (stdin_used) throw input_error("only one argument can be read from stdin");
                stdin_used = true;
                val = read_stdin();
            }
            if (global) {
                if (name == "format") inv.out.fmt = render::parse_format(val);
                else if (name == "steps") inv.out.steps = true, inv.out.proof = inv.out.proof || val == "proof";
                else if (name == "standalone") inv.out.standalone = true;
                else if (name == "assume") inv.assumptions.push_back(val);
                else if (name == "verify") inv.verify = inv.out.verify = true;
                else if (name == "timeout") inv.timeout = parse_timeout(val);
                else if (name == "limit") core::set_limit(val);
                continue;
            }
            if (!spec->repeatable && inv.values.count(name))
                throw input_error("--" + name + " given twice");
            inv.values[name].push_back(val);
        } else {
            if (a == "-" && !cmd.reads_files) {
                if (stdin_used) throw input_error("only one argument can be read from stdin");
                stdin_used = true;
                a = read_stdin();
            }
            inv.args.push_back(a);
        }
    }
    int n = static_cast<int>(inv.args.size());
    if (n < cmd.min_args || n > cmd.max_args) {
        if (n == 0) throw input_error(cmd.name + " needs an argument: sdomain " + cmd.usage);
        throw input_error(cmd.name + " takes " +
                          (cmd.min_args == cmd.max_args ? std::to_string(cmd.min_args)
                                                        : std::to_string(cmd.min_args) + " to " + std::to_string(cmd.max_args)) +
                          " argument" + (cmd.max_args == 1 ? "" : "s") + ", not " + std::to_string(n) +
                          " (quote an expression that contains spaces)");
    }
    // The time limit: a cooperative deadline for this command (nested runs -- the tour,
    // batch lines -- live inside the outer one), and in the CLI executable the hard
    // backstop. Only a timer we set is cleared again (an embedding program, e.g. a fuzzer,
    // may have its own).
    static int depth = 0;
    double seconds = cmd.own_timeout ? 0 : inv.timeout;
    core::deadline_scope deadline(depth == 0 ? seconds : 0);
    struct scope {
        bool armed;
        explicit scope(double t) : armed(depth++ == 0 && t > 0) { if (armed) arm_timeout(t); }
        ~scope() {
            --depth;
            if (armed) arm_timeout(0);
        }
    } alarm(seconds);
    return cmd.run(inv);
}

} // namespace

bool register_command(command_spec spec) {
    std::string name = spec.name;
    registry().emplace(name, std::move(spec));
    return true;
}

const std::map<std::string, command_spec>& commands() { return registry(); }

int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
    // --limit holds for this command only (batch lines and Python calls share the process)
    struct restore_limits {
        core::engine_limits saved = core::limits();
        ~restore_limits() { core::limits() = saved; }
    } restore;
    try {
        return dispatch(argv, out);
    } catch (const input_error& e) {
        err << "error: " << describe(e) << "\n";
        return 2;
    } catch (const unsupported_error& e) {
        err << "error: " << describe(e) << "\n";
        return 3;
    } catch (const core::time_limit_error& e) {
        err << "error: " << e.what() << "\n";
        return 3;
    } catch (const std::bad_alloc&) {
        err << "error: out of memory (the problem is too large)\n";
        return 3;
    } catch (const std::length_error&) {
        err << "error: out of memory (the problem is too large)\n";
        return 3;
    } catch (const std::exception& e) {
        err << "error: internal error: " << e.what() << " (please report this as a bug)\n";
        return 1;
    }
}

} // namespace sdomain::cli
