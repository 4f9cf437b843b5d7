// Group method of data handling (Ivakhnenko): a self-organising polynomial model.
// Layer by layer, every pair of the previous layer's outputs u, v gets partial
// descriptions y = Σ c_t b_t over subsets of b = {1, u, v, uv, u², v²}, ranked by the
// symmetric regularity criterion — fitted on the even rows and checked on the odd ones and
// the other way round, Δ² = (Σ_B (y − ŷ_A)² + Σ_A (y − ŷ_B)²) / Σ y² — times (1 + p·c)
// for parsimony, c bounding the monomials of the description's expansion; the coefficients are then fitted on all rows. The best `keep` feed the next layer; building stops when the best
// criterion no longer improves. The result is expanded into a polynomial of the inputs.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

namespace verstak::ins {

/// A polynomial of the input arguments: monomial (exponent per argument) → coefficient.
class Polynomial
{
public:
    Polynomial() = default;
    static Polynomial constant(double c, std::size_t arguments);
    static Polynomial argument(std::size_t index, std::size_t arguments);

    double operator()(const double* args) const;
    /// Its gradient with respect to the arguments.
    Eigen::VectorXd gradient(const double* args) const;
    Polynomial operator*(const Polynomial& other) const;
    Polynomial operator+(const Polynomial& other) const;
    Polynomial scaled(double factor) const;
    /// Drop terms whose coefficient is below `tolerance` in magnitude.
    Polynomial pruned(double tolerance) const;

    const std::map<std::vector<int>, double>& terms() const { return terms_; }
    std::size_t arguments() const { return arguments_; }
    int degree() const;
    std::string text(const std::vector<std::string>& names, int digits = 4) const;

private:
    std::size_t arguments_ = 0;
    std::map<std::vector<int>, double> terms_;
};

struct GmdhOptions
{
    int maxLayers = 3;
    int keep = 6;            ///< F: best models carried to the next layer
    double parsimony = 0.05; ///< criterion × (1 + parsimony · monomials)
};

struct GmdhModel
{
    Polynomial polynomial;   ///< empty = the null model ŷ = 0
    double criterion = 1.0;  ///< regularity criterion of the chosen model (null model: 1)
    int layers = 0;
    bool isNull() const { return polynomial.terms().empty(); }
};

/// Build the model of y from the columns of X (rows = samples). Needs at least 6 rows;
/// with fewer, or if nothing beats ŷ = 0 on the check sample, returns the null model.
GmdhModel buildGmdh(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GmdhOptions& options = {});

} // namespace verstak::ins
