#include "ins/gmdh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace verstak::ins {

Polynomial Polynomial::constant(double c, std::size_t arguments)
{
    Polynomial p;
    p.arguments_ = arguments;
    if (c != 0.0)
        p.terms_[std::vector<int>(arguments, 0)] = c;
    return p;
}

Polynomial Polynomial::argument(std::size_t index, std::size_t arguments)
{
    Polynomial p;
    p.arguments_ = arguments;
    std::vector<int> powers(arguments, 0);
    powers[index] = 1;
    p.terms_[powers] = 1.0;
    return p;
}

double Polynomial::operator()(const double* args) const
{
    double sum = 0.0;
    for (const auto& [powers, c] : terms_)
    {
        double term = c;
        for (std::size_t i = 0; i < powers.size(); ++i)
            for (int e = 0; e < powers[i]; ++e)
                term *= args[i];
        sum += term;
    }
    return sum;
}

Eigen::VectorXd Polynomial::gradient(const double* args) const
{
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(arguments_));
    for (const auto& [powers, c] : terms_)
        for (std::size_t i = 0; i < powers.size(); ++i)
        {
            if (powers[i] == 0)
                continue;
            double term = c * powers[i];
            for (std::size_t j = 0; j < powers.size(); ++j)
                for (int e = 0; e < powers[j] - (j == i ? 1 : 0); ++e)
                    term *= args[j];
            g(static_cast<Eigen::Index>(i)) += term;
        }
    return g;
}

Polynomial Polynomial::operator*(const Polynomial& other) const
{
    Polynomial p;
    p.arguments_ = std::max(arguments_, other.arguments_);
    for (const auto& [a, ca] : terms_)
        for (const auto& [b, cb] : other.terms_)
        {
            std::vector<int> powers(p.arguments_, 0);
            for (std::size_t i = 0; i < a.size(); ++i)
                powers[i] += a[i];
            for (std::size_t i = 0; i < b.size(); ++i)
                powers[i] += b[i];
            p.terms_[powers] += ca * cb;
        }
    return p;
}

Polynomial Polynomial::operator+(const Polynomial& other) const
{
    Polynomial p = *this;
    p.arguments_ = std::max(arguments_, other.arguments_);
    for (const auto& [powers, c] : other.terms_)
        p.terms_[powers] += c;
    return p;
}

Polynomial Polynomial::scaled(double factor) const
{
    Polynomial p = *this;
    for (auto& [powers, c] : p.terms_)
        c *= factor;
    return p;
}

Polynomial Polynomial::pruned(double tolerance) const
{
    Polynomial p;
    p.arguments_ = arguments_;
    for (const auto& [powers, c] : terms_)
        if (std::abs(c) > tolerance)
            p.terms_[powers] = c;
    return p;
}

int Polynomial::degree() const
{
    int d = 0;
    for (const auto& [powers, c] : terms_)
    {
        int sum = 0;
        for (int e : powers)
            sum += e;
        d = std::max(d, sum);
    }
    return d;
}

std::string Polynomial::text(const std::vector<std::string>& names, int digits) const
{
    if (terms_.empty())
        return "0";
    std::string out;
    for (const auto& [powers, c] : terms_)
    {
        char number[32];
        std::snprintf(number, sizeof number, "%.*g", digits, std::abs(c));
        out += out.empty() ? (c < 0 ? "−" : "") : (c < 0 ? " − " : " + ");
        std::string monomial;
        for (std::size_t i = 0; i < powers.size(); ++i)
            if (powers[i] > 0)
            {
                monomial += (monomial.empty() ? "" : "·") + (i < names.size() ? names[i] : "x" + std::to_string(i + 1));
                if (powers[i] > 1)
                    monomial += "^" + std::to_string(powers[i]);
            }
        out += number;
        if (!monomial.empty())
            out += "·" + monomial;
    }
    return out;
}

namespace {

/// A partial description: its values on all rows and how to expand it (parents in the
/// previous layer, the basis terms used and their coefficients). Polynomials are expanded
/// only for the chosen model.
struct Candidate
{
    Eigen::VectorXd values;
    double score = std::numeric_limits<double>::infinity();
    double criterion = 1.0;
    int u = -1, v = -1;           ///< parents (indices into the previous layer); layer 0: u = the argument
    std::vector<int> basis;       ///< indices into {1, u, v, uv, u², v²} (single input: {1, u, u²})
    std::vector<double> coefficients;
    double complexity = 1.0;      ///< bound on the monomials of its expansion (parsimony counts these)
};

/// Least squares of y on the columns `used` of the basis through a Gram matrix; false if
/// the columns are (nearly) collinear.
bool solveSubset(const Eigen::MatrixXd& gram, const Eigen::VectorXd& moment, const std::vector<int>& used,
                 Eigen::VectorXd& c)
{
    const int terms = static_cast<int>(used.size());
    Eigen::MatrixXd G(terms, terms);
    Eigen::VectorXd m(terms);
    for (int i = 0; i < terms; ++i)
    {
        m(i) = moment(used[static_cast<std::size_t>(i)]);
        for (int j = 0; j < terms; ++j)
            G(i, j) = gram(used[static_cast<std::size_t>(i)], used[static_cast<std::size_t>(j)]);
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
    if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 1e-12 * std::max(1.0, G.trace()))
        return false;
    c = ldlt.solve(m);
    return c.allFinite();
}

/// All partial descriptions of the pair (u, v) (v < 0: a single input). Each subset of
/// the basis is fitted on the even rows and checked on the odd ones and the other way
/// round (the symmetric regularity criterion); its coefficients come from all rows.
void fitPair(const std::vector<Candidate>& layer, int u, int v, const Eigen::VectorXd& y, const GmdhOptions& options,
             std::vector<Candidate>& out)
{
    const Eigen::Index rows = y.size();
    const bool pair = v >= 0;
    const int basisCount = pair ? 6 : 3;
    const Eigen::VectorXd& a = layer[static_cast<std::size_t>(u)].values;
    Eigen::MatrixXd basis(rows, basisCount);
    basis.col(0).setOnes();
    basis.col(1) = a;
    if (pair)
    {
        const Eigen::VectorXd& b = layer[static_cast<std::size_t>(v)].values;
        basis.col(2) = b;
        basis.col(3) = a.cwiseProduct(b);
        basis.col(4) = a.cwiseProduct(a);
        basis.col(5) = b.cwiseProduct(b);
    }
    else
        basis.col(2) = a.cwiseProduct(a);
    Eigen::MatrixXd gram[2] = {Eigen::MatrixXd::Zero(basisCount, basisCount),
                               Eigen::MatrixXd::Zero(basisCount, basisCount)};
    Eigen::VectorXd moment[2] = {Eigen::VectorXd::Zero(basisCount), Eigen::VectorXd::Zero(basisCount)};
    for (Eigen::Index i = 0; i < rows; ++i)
    {
        gram[i % 2].noalias() += basis.row(i).transpose() * basis.row(i);
        moment[i % 2] += basis.row(i).transpose() * y(i);
    }
    const double cu = layer[static_cast<std::size_t>(u)].complexity;
    const double cv = pair ? layer[static_cast<std::size_t>(v)].complexity : 0.0;
    const double termComplexity[6] = {1.0, cu, pair ? cv : cu * cu, cu * cv, cu * cu, cv * cv};
    const Eigen::MatrixXd gramAll = gram[0] + gram[1];
    const Eigen::VectorXd momentAll = moment[0] + moment[1];
    const double power = y.squaredNorm();
    const Eigen::Index half = rows / 2;
    for (int mask = 1; mask < (1 << basisCount); ++mask)
    {
        std::vector<int> used;
        for (int t = 0; t < basisCount; ++t)
            if (mask & (1 << t))
                used.push_back(t);
        const int terms = static_cast<int>(used.size());
        if (terms >= half)
            continue;
        Eigen::VectorXd c[2], all;
        if (!solveSubset(gram[0], moment[0], used, c[0]) || !solveSubset(gram[1], moment[1], used, c[1]) ||
            !solveSubset(gramAll, momentAll, used, all))
            continue;
        double error = 0.0;
        for (Eigen::Index i = 0; i < rows; ++i)
        {
            const Eigen::VectorXd& fit = c[1 - i % 2]; // fitted on the other half
            double yi = 0.0;
            for (int j = 0; j < terms; ++j)
                yi += fit(j) * basis(i, used[static_cast<std::size_t>(j)]);
            error += (y(i) - yi) * (y(i) - yi);
        }
        Candidate model;
        model.values = Eigen::VectorXd::Zero(rows);
        for (int j = 0; j < terms; ++j)
            model.values += all(j) * basis.col(used[static_cast<std::size_t>(j)]);
        model.criterion = power > 0.0 ? error / power : std::numeric_limits<double>::infinity();
        model.complexity = 0.0;
        for (int t : used)
            model.complexity += termComplexity[t];
        model.score = model.criterion * (1.0 + options.parsimony * model.complexity);
        model.u = u;
        model.v = v;
        model.basis = used;
        model.coefficients.assign(all.data(), all.data() + terms);
        out.push_back(std::move(model));
    }
}

Polynomial expand(const std::vector<std::vector<Candidate>>& layers, std::size_t depth, int index,
                  std::size_t arguments)
{
    const Candidate& c = layers[depth][static_cast<std::size_t>(index)];
    if (depth == 0)
        return Polynomial::argument(static_cast<std::size_t>(c.u), arguments);
    const Polynomial pu = expand(layers, depth - 1, c.u, arguments);
    std::vector<Polynomial> basis = {Polynomial::constant(1.0, arguments), pu};
    if (c.v >= 0)
    {
        const Polynomial pv = expand(layers, depth - 1, c.v, arguments);
        basis.insert(basis.end(), {pv, pu * pv, pu * pu, pv * pv});
    }
    else
        basis.push_back(pu * pu);
    Polynomial p = Polynomial::constant(0.0, arguments);
    for (std::size_t j = 0; j < c.basis.size(); ++j)
        p = p + basis[static_cast<std::size_t>(c.basis[j])].scaled(c.coefficients[j]);
    return p;
}

} // namespace

GmdhModel buildGmdh(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GmdhOptions& options)
{
    GmdhModel result; // the null model unless something beats it
    const Eigen::Index rows = X.rows();
    const std::size_t arguments = static_cast<std::size_t>(X.cols());
    if (rows < 6 || arguments == 0 || y.size() != rows)
        return result;
    std::vector<std::vector<Candidate>> layers(1);
    for (std::size_t i = 0; i < arguments; ++i)
    {
        Candidate input;
        input.values = X.col(static_cast<Eigen::Index>(i));
        input.u = static_cast<int>(i);
        layers[0].push_back(std::move(input));
    }
    double best = 1.0; // the null model's score
    for (int depth = 1; depth <= options.maxLayers; ++depth)
    {
        const std::vector<Candidate>& layer = layers.back();
        std::vector<Candidate> next;
        const int count = static_cast<int>(layer.size());
        if (count == 1)
            fitPair(layer, 0, -1, y, options, next);
        for (int i = 0; i < count; ++i)
            for (int j = i + 1; j < count; ++j)
                fitPair(layer, i, j, y, options, next);
        if (next.empty())
            break;
        const std::size_t keep = std::min<std::size_t>(next.size(), static_cast<std::size_t>(std::max(1, options.keep)));
        std::partial_sort(next.begin(), next.begin() + static_cast<std::ptrdiff_t>(keep), next.end(),
                          [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
        next.resize(keep);
        if (!(next.front().score < best * (1.0 - 1e-9)))
            break;
        best = next.front().score;
        result.criterion = next.front().criterion;
        result.layers = depth;
        layers.push_back(std::move(next));
    }
    if (result.layers > 0)
        result.polynomial = expand(layers, layers.size() - 1, 0, arguments).pruned(1e-12);
    return result;
}

} // namespace verstak::ins
