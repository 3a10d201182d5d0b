// The one place where SLICOT's Fortran calling convention is handled: prototypes of the
// routines used by avcosim::robust, column-major buffers that satisfy Fortran's leading
// dimension rules, and INFO codes turned into exceptions that name the routine.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>

namespace avcosim::robust::slicot {

using Int = int;        // gfortran default INTEGER
using Logical = int;    // gfortran default LOGICAL (4 bytes)
using Length = std::size_t;  // hidden CHARACTER length argument appended by gfortran

// A SLICOT routine reported INFO != 0.
class SlicotError : public std::runtime_error {
public:
    SlicotError(std::string routine, int info, const std::string& explanation);
    const std::string& routine() const { return routine_; }
    int info() const { return info_; }

private:
    std::string routine_;
    int info_;
};

// Meaning of each positive INFO value of a routine, from its documentation.
using InfoMeanings = std::map<int, std::string>;

// Throws SlicotError when info != 0, explaining negative values (an illegal argument, which is
// a bug in the wrapper) and positive values through `meanings`.
void checkInfo(const char* routine, int info, const InfoMeanings& meanings);

// Fortran requires a leading dimension >= 1 even for empty arrays.
inline Int leading(Eigen::Index rows) { return static_cast<Int>(rows > 0 ? rows : 1); }

// A column-major copy with at least one row and one column, so that the pointer handed to
// Fortran is never null and the leading dimension is valid; the wrapped routine reads only
// the leading rows x cols part.
Eigen::MatrixXd fortranCopy(const Eigen::MatrixXd& m);
// An uninitialised output buffer of at least rows x cols (and at least 1 x 1).
Eigen::MatrixXd fortranBuffer(Eigen::Index rows, Eigen::Index cols);

}  // namespace avcosim::robust::slicot

// Prototypes of the SLICOT 5.0 routines used (argument lists checked against that release).
extern "C" {
using avcosim::robust::slicot::Int;
using avcosim::robust::slicot::Length;
using avcosim::robust::slicot::Logical;

void ab13dd_(const char* dico, const char* jobe, const char* equil, const char* jobd, const Int* n,
             const Int* m, const Int* p, double* fpeak, double* a, const Int* lda, double* e,
             const Int* lde, double* b, const Int* ldb, double* c, const Int* ldc, double* d,
             const Int* ldd, double* gpeak, const double* tol, Int* iwork, double* dwork,
             const Int* ldwork, std::complex<double>* cwork, const Int* lcwork, Int* info,
             Length, Length, Length, Length);

void sb10fd_(const Int* n, const Int* m, const Int* np, const Int* ncon, const Int* nmeas,
             const double* gamma, double* a, const Int* lda, double* b, const Int* ldb, double* c,
             const Int* ldc, double* d, const Int* ldd, double* ak, const Int* ldak, double* bk,
             const Int* ldbk, double* ck, const Int* ldck, double* dk, const Int* lddk,
             double* rcond, const double* tol, Int* iwork, double* dwork, const Int* ldwork,
             Logical* bwork, Int* info);

void sb10ad_(const Int* job, const Int* n, const Int* m, const Int* np, const Int* ncon,
             const Int* nmeas, double* gamma, double* a, const Int* lda, double* b, const Int* ldb,
             double* c, const Int* ldc, double* d, const Int* ldd, double* ak, const Int* ldak,
             double* bk, const Int* ldbk, double* ck, const Int* ldck, double* dk,
             const Int* lddk, double* ac, const Int* ldac, double* bc, const Int* ldbc,
             double* cc, const Int* ldcc, double* dc, const Int* lddc, double* rcond,
             const double* gtol, const double* actol, Int* iwork, const Int* liwork,
             double* dwork, const Int* ldwork, Logical* bwork, const Int* lbwork, Int* info);

void ab09ad_(const char* dico, const char* job, const char* equil, const char* ordsel, const Int* n, const Int* m,
             const Int* p, Int* nr, double* a, const Int* lda, double* b, const Int* ldb, double* c, const Int* ldc,
             double* hsv, const double* tol, Int* iwork, double* dwork, const Int* ldwork, Int* iwarn, Int* info,
             Length, Length, Length, Length);

void ab09md_(const char* dico, const char* job, const char* equil, const char* ordsel, const Int* n, const Int* m,
             const Int* p, Int* nr, const double* alpha, double* a, const Int* lda, double* b, const Int* ldb,
             double* c, const Int* ldc, Int* ns, double* hsv, const double* tol, Int* iwork, double* dwork,
             const Int* ldwork, Int* iwarn, Int* info, Length, Length, Length, Length);

void tb01id_(const char* job, const Int* n, const Int* m, const Int* p, double* maxred, double* a, const Int* lda,
             double* b, const Int* ldb, double* c, const Int* ldc, double* scale, Int* info, Length);

void ab13md_(const char* fact, const Int* n, std::complex<double>* z, const Int* ldz, const Int* m,
             const Int* nblock, const Int* itype, double* x, double* bound, double* d, double* g,
             Int* iwork, double* dwork, const Int* ldwork, std::complex<double>* zwork,
             const Int* lzwork, Int* info, Length);
}
