// bench_care: time verstak::solveCare on random stabilisable systems, n = 2 … 50, and
// optionally scipy.linalg.solve_continuous_are on the very same matrices.
//
//   bench_care [--python-peer tests/bench/care_scipy.py] [--python EXE] [--min-time S]
//              [--sizes 2,5,10,20,50] [--keep]
//
// The matrices are generated here (fixed seed) and written to a JSON file in a temporary
// directory, which the Python peer reads; it answers with its timings and its solutions X
// on stdout. Both residuals are computed here by the same formula, so they are comparable.
// Lines starting with '#' are headers; every other line is one row per n.
#include "io/json.h"
#include "numerics/care.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using Eigen::MatrixXd;

namespace {

struct CareCase
{
    int n = 0;
    MatrixXd A, B, Q, R;
};

MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& engine)
{
    std::normal_distribution<double> normal(0.0, 1.0);
    MatrixXd m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i)
            m(i, j) = normal(engine);
    return m;
}

/// Generically unstable A, m = 1 + n/5 inputs, Q and R symmetric positive definite.
CareCase makeCase(int n, std::uint64_t seed)
{
    std::mt19937_64 engine(seed);
    const Eigen::Index m = 1 + n / 5;
    CareCase c;
    c.n = n;
    c.A = randomMatrix(n, n, engine);
    c.B = randomMatrix(n, m, engine);
    const MatrixXd C = randomMatrix(n, n, engine);
    c.Q = C.transpose() * C / static_cast<double>(n) + MatrixXd::Identity(n, n);
    const MatrixXd D = randomMatrix(m, m, engine);
    c.R = D.transpose() * D / static_cast<double>(m) + MatrixXd::Identity(m, m);
    return c;
}

double relativeResidual(const CareCase& c, const MatrixXd& X)
{
    const MatrixXd G = c.B * c.R.llt().solve(c.B.transpose());
    const MatrixXd residual = c.A.transpose() * X + X * c.A - X * G * X + c.Q;
    return residual.norm() / ((c.A.transpose() * X).norm() + (X * c.A).norm() + (X * G * X).norm() + c.Q.norm());
}

/// Median wall time in milliseconds of at least 5 calls and at least `minSeconds` in total.
template <typename Call>
double medianMilliseconds(Call&& call, double minSeconds)
{
    using Clock = std::chrono::steady_clock;
    call();  // warm-up: page faults, lazy initialisation
    std::vector<double> times;
    const auto start = Clock::now();
    while (times.size() < 5 ||
           (std::chrono::duration<double>(Clock::now() - start).count() < minSeconds && times.size() < 100000)) {
        const auto t0 = Clock::now();
        call();
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
    return times[times.size() / 2];
}

std::string shellQuoted(const std::string& text)
{
    std::string quoted = "'";
    for (char c : text)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

/// The interpreter for the peer: --python, else $VERSTAK_PYTHON, else Debian's
/// /usr/bin/python3 (where python3-scipy lives; a python3 earlier on PATH may be a
/// virtual environment without it), else python3 from PATH.
std::string defaultPython()
{
    if (const char* fromEnvironment = std::getenv("VERSTAK_PYTHON"); fromEnvironment && *fromEnvironment)
        return fromEnvironment;
    if (std::filesystem::exists("/usr/bin/python3"))
        return "/usr/bin/python3";
    return "python3";
}

struct Options
{
    std::string pythonPeer;
    std::string python = defaultPython();
    double minSeconds = 0.3;
    std::vector<int> sizes{2, 5, 10, 20, 50};
    bool keepFiles = false;
};

[[noreturn]] void usage(const char* problem)
{
    if (problem)
        std::cerr << "bench_care: " << problem << "\n";
    std::cerr << "usage: bench_care [--python-peer care_scipy.py] [--python EXE] [--min-time SECONDS]\n"
                 "                  [--sizes 2,5,10,20,50] [--keep]\n";
    std::exit(problem ? 2 : 0);
}

Options parseArguments(int argc, char** argv)
{
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string argument = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                usage((argument + " needs a value").c_str());
            return argv[++i];
        };
        if (argument == "--python-peer")
            options.pythonPeer = value();
        else if (argument == "--python")
            options.python = value();
        else if (argument == "--min-time")
            options.minSeconds = std::stod(value());
        else if (argument == "--sizes") {
            options.sizes.clear();
            std::stringstream list(value());
            for (std::string item; std::getline(list, item, ',');)
                options.sizes.push_back(std::stoi(item));
        } else if (argument == "--keep")
            options.keepFiles = true;
        else if (argument == "--help" || argument == "-h")
            usage(nullptr);
        else
            usage(("unknown argument " + argument).c_str());
    }
    return options;
}

struct PeerResult
{
    double milliseconds = 0.0;
    MatrixXd X;
};

/// Write the cases, run the peer on them and read back its timings and solutions.
std::vector<PeerResult> runPeer(const Options& options, const std::vector<CareCase>& cases, std::string& version)
{
    namespace fs = std::filesystem;
    const fs::path directory = fs::temp_directory_path() / ("verstak-bench-care-" + std::to_string(::getpid()));
    fs::create_directories(directory);
    const fs::path caseFile = directory / "care_cases.json";
    {
        verstak::Json document;
        document["cases"] = verstak::Json::array();
        for (const auto& c : cases)  // nlohmann writes doubles with round-trip precision
            document["cases"].push_back({{"n", c.n}, {"A", verstak::toJson(c.A)}, {"B", verstak::toJson(c.B)},
                                         {"Q", verstak::toJson(c.Q)}, {"R", verstak::toJson(c.R)}});
        std::ofstream(caseFile) << document.dump();
    }
    // One BLAS thread, like the C++ side, so that the comparison is of algorithms.
    const std::string command = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 " +
                                shellQuoted(options.python) + " " + shellQuoted(options.pythonPeer) +
                                " --min-time " + std::to_string(options.minSeconds) + " " +
                                shellQuoted(caseFile.string());
    std::string output;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        throw std::runtime_error("cannot run " + command);
    char buffer[65536];
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        output.append(buffer, got);
    const int status = ::pclose(pipe);
    if (!options.keepFiles)
        fs::remove_all(directory);
    if (status != 0)
        throw std::runtime_error("the Python peer failed (" +
                                 (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                    : "wait status " + std::to_string(status)) +
                                 "): " + command);

    const verstak::Json answer = verstak::parseJson(output, "output of " + options.pythonPeer);
    version = answer.value("scipy", std::string("?"));
    const verstak::JsonField results = verstak::JsonField::root(answer, options.pythonPeer)["results"];
    if (results.size() != cases.size())
        throw std::runtime_error("the Python peer returned " + std::to_string(results.size()) + " results for " +
                                 std::to_string(cases.size()) + " cases");
    std::vector<PeerResult> peer(cases.size());
    for (std::size_t k = 0; k < cases.size(); ++k) {
        if (results[k]["n"].integer() != cases[k].n)
            throw std::runtime_error("the Python peer's results are out of order");
        peer[k].milliseconds = results[k]["median_ms"].number();
        peer[k].X = results[k]["X"].matrix();
    }
    return peer;
}

} // namespace

int main(int argc, char** argv)
{
    const Options options = parseArguments(argc, argv);
    constexpr std::uint64_t kSeed = 20240611u;
    std::vector<CareCase> cases;
    for (int n : options.sizes)
        cases.push_back(makeCase(n, kSeed + static_cast<std::uint64_t>(n)));

    try {
        std::vector<double> ours(cases.size());
        std::vector<double> ourResiduals(cases.size());
        std::vector<int> steps(cases.size());
        for (std::size_t k = 0; k < cases.size(); ++k) {
            const CareCase& c = cases[k];
            const auto solution = verstak::solveCare(c.A, c.B, c.Q, c.R);
            ourResiduals[k] = relativeResidual(c, solution.X);
            steps[k] = solution.refinementSteps;
            ours[k] = medianMilliseconds([&] { (void)verstak::solveCare(c.A, c.B, c.Q, c.R); }, options.minSeconds);
        }
        std::string scipyVersion;
        std::vector<PeerResult> peer;
        if (!options.pythonPeer.empty())
            peer = runPeer(options, cases, scipyVersion);

        std::printf("# CARE: verstak::solveCare (balancing, ordered Schur by Eigen Hessenberg + Francis QR + LAPACK dtrsen, Newton refinement when the residual asks)%s\n",
                    peer.empty() ? "" : (" vs scipy " + scipyVersion + " solve_continuous_are").c_str());
        std::printf("# median wall time per solve; rel.res = |AtX+XA-XGX+Q|_F / (|AtX|+|XA|+|XGX|+|Q|), "
                    "both computed here; ratio = verstak/scipy; m = 1 + n/5 inputs, seed %llu\n",
                    static_cast<unsigned long long>(kSeed));
        if (peer.empty()) {
            std::printf("# %4s %12s %16s %7s\n", "n", "verstak_ms", "verstak_relres", "newton");
            for (std::size_t k = 0; k < cases.size(); ++k)
                std::printf("  %4d %12.4f %16.2e %7d\n", cases[k].n, ours[k], ourResiduals[k], steps[k]);
        } else {
            std::printf("# %4s %12s %12s %8s %16s %16s %7s\n", "n", "verstak_ms", "scipy_ms", "ratio", "verstak_relres",
                        "scipy_relres", "newton");
            for (std::size_t k = 0; k < cases.size(); ++k)
                std::printf("  %4d %12.4f %12.4f %8.3f %16.2e %16.2e %7d\n", cases[k].n, ours[k], peer[k].milliseconds,
                            ours[k] / peer[k].milliseconds, ourResiduals[k], relativeResidual(cases[k], peer[k].X),
                            steps[k]);
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "bench_care: %s\n", error.what());
        return 1;
    }
    return 0;
}
