// sdomain batch FILE|-: JSON lines in, JSON lines out, in the same order.
//
// Each input line is {"command": "routh", "args": [...], "assume": [...], "options": {...}}
// and gives one output line {"line": N, "status": S, "result": {...}} or
// {"line": N, "status": S, "error": "error: ..."}. Lines are independent: a bad line is
// reported in place and the batch goes on. --jobs N runs N worker processes (GiNaC is not
// thread-safe, so parallelism is by process); worker k takes lines k, k+N, k+2N, ... and
// the parent merges their output in input order, so the output does not depend on N.
// --timeout applies to each line: a worker that runs out of time is replaced and that
// line reports exit status 3.
#include "cli/common.h"
#include "core/deadline.h"
#include "core/errors.h"
#include "render/hurwitz_render.h"
#include "render/options.h"
#include "stability/fast_count.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace sdomain::cli {
namespace {

using json = nlohmann::ordered_json;

std::string one_line_error(int line, int status, const std::string& message) {
    json j;
    j["line"] = line;
    j["status"] = status;
    j["error"] = message;
    return j.dump();
}

// argv for one input line (throws input_error when the line is malformed).
std::vector<std::string> argv_of(const std::string& text, double& timeout) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw input_error(std::string("not a JSON object: ") + e.what());
    }
    if (!j.is_object()) throw input_error("a batch line is a JSON object");
    if (!j.contains("command") || !j["command"].is_string()) throw input_error("missing \"command\"");
    std::string cmd = j["command"];
    if (cmd == "batch" || cmd == "tour") throw input_error("\"" + cmd + "\" cannot run inside a batch");
    std::vector<std::string> argv{cmd};
    if (j.contains("args")) {
        if (!j["args"].is_array()) throw input_error("\"args\" must be a list of strings");
        for (const auto& a : j["args"]) {
            if (!a.is_string()) throw input_error("\"args\" must be a list of strings");
            argv.push_back(a.get<std::string>());
        }
    }
    if (j.contains("assume")) {
        if (!j["assume"].is_array()) throw input_error("\"assume\" must be a list of strings");
        for (const auto& a : j["assume"]) {
            if (!a.is_string()) throw input_error("\"assume\" must be a list of strings");
            argv.push_back("--assume");
            argv.push_back(a.get<std::string>());
        }
    }
    if (j.contains("options")) {
        if (!j["options"].is_object()) throw input_error("\"options\" must be an object");
        for (const auto& item : j["options"].items()) {
            const std::string k = item.key();
            const json& v = item.value();
            if (k == "format") continue; // batch output is always JSON
            if (k == "timeout") {        // applied by the worker to this line
                // a number, or a string that holds one (std::stod: invalid_argument or
                // out_of_range)
                bool ok = v.is_number() || v.is_string();
                if (ok && v.is_number()) timeout = v.get<double>();
                if (ok && v.is_string()) {
                    try {
                        timeout = std::stod(v.get<std::string>());
                    } catch (const std::invalid_argument&) {
                        ok = false;
                    } catch (const std::out_of_range&) {
                        ok = false;
                    }
                }
                if (!ok) throw input_error("option \"timeout\" must be a number of seconds");
                continue;
            }
            auto add = [&](const json& x) {
                if (x.is_boolean()) {
                    if (x.get<bool>()) argv.push_back("--" + k);
                } else if (x.is_string()) {
                    argv.push_back("--" + k);
                    argv.push_back(x.get<std::string>());
                } else if (x.is_number()) {
                    argv.push_back("--" + k);
                    argv.push_back(x.dump());
                } else {
                    throw input_error("option \"" + k + "\" must be a string, number or boolean");
                }
            };
            if (v.is_array())
                for (const auto& x : v) add(x);
            else
                add(v);
        }
    }
    argv.push_back("--format");
    argv.push_back("json");
    return argv;
}

// The fast lane: a line that is exactly {"command": "hurwitz", "args": ["COEFFS"]} is
// answered without the JSON parser and the dispatcher (numeric stability checks by the
// hundred thousand). Anything else, or anything unusual, takes the general path, which
// writes the same bytes for it.
bool fast_hurwitz(int line, const std::string& text, std::string& out) {
    size_t i = 0;
    auto ws = [&] {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    };
    auto lit = [&](const char* t) {
        ws();
        size_t n = std::strlen(t);
        if (text.compare(i, n, t) != 0) return false;
        i += n;
        return true;
    };
    if (!lit("{") || !lit("\"command\"") || !lit(":") || !lit("\"hurwitz\"") || !lit(",") || !lit("\"args\"") ||
        !lit(":") || !lit("[") || !lit("\""))
        return false;
    size_t end = text.find('"', i);
    if (end == std::string::npos || text.find('\\', i) < end) return false;
    size_t from = i;
    i = end + 1;
    if (!lit("]") || !lit("}")) return false;
    ws();
    if (i != text.size()) return false;
    static thread_local std::vector<std::int64_t> c;
    int column = 0;
    if (!stability::parse_coefficients(text.data() + from, text.data() + end, c, column) || c.size() > 101)
        return false;
    bool nonzero = false;
    for (auto v : c) nonzero = nonzero || v != 0;
    if (!nonzero) return false;
    stability::fast_counts r = stability::count_roots_fast(c);
    size_t first = 0;
    while (c[first] == 0) ++first;
    out = "{\"line\":" + std::to_string(line) + ",\"status\":0,\"result\":" +
          render::hurwitz_json(static_cast<int>(c.size() - first) - 1, r) + "}";
    return true;
}

std::string run_line(int line, const std::string& text, double timeout) {
    if (text.find_first_not_of(" \t") == std::string::npos) return one_line_error(line, 2, "error: empty line");
    std::vector<std::string> argv;
    try {
        argv = argv_of(text, timeout);
    } catch (const input_error& e) {
        return one_line_error(line, 2, std::string("error: ") + e.what());
    }
    std::ostringstream out, err;
    int status;
    {
        core::deadline_scope deadline(timeout);
        arm_timeout(timeout);
        status = run(argv, out, err);
        arm_timeout(0);
    }
    if (status == 0) {
        std::string r = out.str();
        while (!r.empty() && (r.back() == '\n' || r.back() == '\r')) r.pop_back();
        return "{\"line\":" + std::to_string(line) + ",\"status\":0,\"result\":" + r + "}";
    }
    std::string e = err.str();
    while (!e.empty() && e.back() == '\n') e.pop_back();
    if (auto nl = e.find('\n'); nl != std::string::npos) e = e.substr(0, nl);
    return one_line_error(line, status, e);
}

bool write_all(int fd, const std::string& s) {
    size_t done = 0;
    while (done < s.size()) {
        ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n <= 0) return false;
        done += static_cast<size_t>(n);
    }
    return true;
}

// A worker process: lines first, first+step, ... of `lines`, one output line each.
struct worker {
    pid_t pid = -1;
    int fd = -1;
    std::string buffer;
    size_t pos = 0;  // start of the unread part of buffer
    size_t next = 0; // index (into lines) of the next line it will answer
};

worker spawn(const std::vector<std::string>& lines, size_t first, size_t step, size_t skip,
             double timeout) {
    int p[2];
    if (::pipe(p) != 0) throw std::runtime_error("batch: pipe failed");
    std::cout.flush();
    pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("batch: fork failed");
    if (pid == 0) {
        ::close(p[0]);
        // Errors travel in the output lines; the worker's own stderr (e.g. the time-limit
        // message) would only garble the parent's.
        if (FILE* null = std::fopen("/dev/null", "w")) ::dup2(::fileno(null), 2);
        render::set_compact_json(true);
        // Output is buffered, but flushed before every line that takes the general path:
        // if such a line kills the worker (time limit), every earlier answer has arrived,
        // so the parent knows which line it was.
        std::string pending;
        for (size_t i = first; i < lines.size(); i += step) {
            int line = static_cast<int>(skip + i + 1);
            std::string fast;
            if (fast_hurwitz(line, lines[i], fast)) {
                pending += fast;
                pending += '\n';
                if (pending.size() < 60000) continue;
            } else {
                if (!write_all(p[1], pending)) ::_exit(0);
                pending = run_line(line, lines[i], timeout) + "\n";
            }
            if (!write_all(p[1], pending)) ::_exit(0);
            pending.clear();
        }
        if (!write_all(p[1], pending)) ::_exit(0);
        ::close(p[1]);
        ::_exit(0);
    }
    ::close(p[1]);
    worker w;
    w.pid = pid;
    w.fd = p[0];
    w.next = first;
    return w;
}

// The next line from a worker; false at end of file.
bool read_line(worker& w, std::string& line) {
    while (true) {
        auto nl = w.buffer.find('\n', w.pos);
        if (nl != std::string::npos) {
            line.assign(w.buffer, w.pos, nl - w.pos);
            w.pos = nl + 1;
            return true;
        }
        if (w.pos > 0) { // keep only the unread tail
            w.buffer.erase(0, w.pos);
            w.pos = 0;
        }
        char chunk[65536];
        ssize_t n = ::read(w.fd, chunk, sizeof chunk);
        if (n <= 0) return false;
        w.buffer.append(chunk, static_cast<size_t>(n));
    }
}

int run_batch(invocation& inv) {
    std::vector<std::string> lines;
    {
        std::ifstream file;
        std::istream* src = &std::cin;
        if (inv.args[0] != "-") {
            file.open(inv.args[0]);
            if (!file) throw input_error("cannot read the batch file " + inv.args[0]);
            src = &file;
        }
        std::string l;
        while (std::getline(*src, l)) {
            if (!l.empty() && l.back() == '\r') l.pop_back();
            lines.push_back(l);
        }
    }
    long skip = 0, jobs = 1;
    try {
        skip = inv.has("skip") ? std::stol(inv.value("skip")) : 0;
        jobs = inv.has("jobs") ? std::stol(inv.value("jobs")) : 1;
    } catch (const std::invalid_argument&) {
        throw input_error("--skip and --jobs take whole numbers");
    } catch (const std::out_of_range&) {
        throw input_error("--skip and --jobs take whole numbers");
    }
    if (skip < 0 || jobs < 1 || jobs > 256) throw input_error("--skip must be >= 0 and --jobs 1..256");
    size_t start = std::min(lines.size(), static_cast<size_t>(skip));
    std::vector<std::string> todo(lines.begin() + static_cast<long>(start), lines.end());
    // empty lines are skipped but keep their numbers
    size_t total = todo.size();
    size_t n = std::min(static_cast<size_t>(jobs), std::max<size_t>(total, 1));
    bool progress = !inv.has("quiet") && total >= 1000;

    std::vector<worker> workers;
    for (size_t k = 0; k < n; ++k) workers.push_back(spawn(todo, k, n, start, inv.timeout));
    std::ostream& os = *inv.os;
    auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    for (size_t i = 0; i < total; ++i) {
        worker& w = workers[i % n];
        std::string line;
        if (read_line(w, line)) {
            os << line << "\n";
        } else {
            // The worker died on line i: report it, start a new one after it.
            int st = 0;
            ::waitpid(w.pid, &st, 0);
            ::close(w.fd);
            int code = WIFEXITED(st) ? WEXITSTATUS(st) : 1;
            // the same words as a line the deadline ended in the worker: which of the two
            // stops a line depends on where it spends its time
            std::string why = code == 3 ? std::string("error: ") + core::time_limit_error().what()
                              : WIFSIGNALED(st) ? "error: internal error: the worker crashed (signal " +
                                                      std::to_string(WTERMSIG(st)) + ")"
                                                : "error: internal error: the worker stopped";
            os << one_line_error(static_cast<int>(start + i + 1), code == 3 ? 3 : 1, why) << "\n";
            w = spawn(todo, i + n, n, start, inv.timeout);
        }
        if (progress) {
            auto now = std::chrono::steady_clock::now();
            if (now - last > std::chrono::seconds(1) || i + 1 == total) {
                last = now;
                double secs = std::chrono::duration<double>(now - t0).count();
                double rate = (i + 1) / std::max(secs, 1e-9);
                std::fprintf(stderr, "batch: %zu/%zu lines, %.0f lines/s, ETA %.0f s\n", i + 1, total, rate,
                             (total - i - 1) / std::max(rate, 1e-9));
            }
        }
    }
    os.flush();
    for (auto& w : workers) {
        ::close(w.fd);
        int st;
        ::waitpid(w.pid, &st, 0);
    }
    return 0;
}

const bool registered = register_command({
    "batch",
    "run many commands from JSON lines (one result line each, same order)",
    "batch FILE|-",
    "Each line: {\"command\": \"routh\", \"args\": [\"s^3+2*s^2+s+2\"], \"assume\": [\"K>0\"],\n"
    "\"options\": {\"shift\": \"1\", \"steps\": true}}. Each output line: {\"line\": N, \"status\": S,\n"
    "\"result\": {...}} or {\"line\": N, \"status\": S, \"error\": \"...\"} - a bad line is reported\n"
    "in place and does not stop the batch. --timeout applies to each line. Resume a batch\n"
    "with --skip N (the lines already done). Across machines, split the file (split -l) and\n"
    "run one batch per part (GNU parallel, a job array), then concatenate the outputs.",
    {{"jobs", "N", "worker processes (default 1); the output is the same for every N"},
     {"skip", "N", "skip the first N lines (resume an interrupted batch)"},
     {"quiet", "", "no progress lines on stderr"}},
    1,
    1,
    run_batch,
    true,
    true,
});

} // namespace
} // namespace sdomain::cli
