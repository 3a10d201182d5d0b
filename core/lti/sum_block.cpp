#include "core/lti/sum_block.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace avcosim::lti {
namespace {

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

// Reads the tokens of an expression one by one, skipping blanks.
class Scanner {
public:
    Scanner(const std::string& text) : text_(text) {}
    void skipBlanks() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool atEnd() { skipBlanks(); return pos_ == text_.size(); }
    bool accept(char c) {
        skipBlanks();
        if (pos_ < text_.size() && text_[pos_] == c) { ++pos_; return true; }
        return false;
    }
    std::string name() {
        skipBlanks();
        const auto start = pos_;
        while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
        return text_.substr(start, pos_ - start);
    }
    std::size_t position() const { return pos_; }

private:
    const std::string& text_;
    std::size_t pos_ = 0;
};

}  // namespace

SumBlock parseSumBlock(const std::string& expression) {
    auto fail = [&](const std::string& what, std::size_t at) {
        throw std::invalid_argument("sum block \"" + expression + "\": " + what + " at character " +
                                    std::to_string(at));
    };
    Scanner scan(expression);
    SumBlock sum;
    sum.output = scan.name();
    if (sum.output.empty()) fail("expected the output signal name", scan.position());
    if (!scan.accept('=')) fail("expected '=' after the output name", scan.position());
    do {
        double sign = 1.0;
        // The first term's '+' is optional, every later term needs its sign.
        if (scan.accept('-')) sign = -1.0;
        else if (!scan.accept('+') && !sum.terms.empty()) fail("expected '+' or '-'", scan.position());
        std::string signal = scan.name();
        if (signal.empty()) fail("expected a signal name", scan.position());
        const bool repeated = std::any_of(sum.terms.begin(), sum.terms.end(),
                                          [&](const SumBlock::Term& t) { return t.signal == signal; });
        if (repeated) fail("signal '" + signal + "' appears twice", scan.position());
        if (signal == sum.output) fail("signal '" + signal + "' is both output and input", scan.position());
        sum.terms.push_back({sign, std::move(signal)});
    } while (!scan.atEnd());
    return sum;
}

StateSpace sumBlock(const SumBlock& sum) {
    Eigen::MatrixXd signs(1, static_cast<Eigen::Index>(sum.terms.size()));
    std::vector<std::string> inputs;
    for (std::size_t i = 0; i < sum.terms.size(); ++i) {
        signs(0, static_cast<Eigen::Index>(i)) = sum.terms[i].sign;
        inputs.push_back(sum.terms[i].signal);
    }
    return staticGain(signs, std::move(inputs), {sum.output});
}

StateSpace sumblk(const std::string& expression) { return sumBlock(parseSumBlock(expression)); }

}  // namespace avcosim::lti
