#pragma once
/// Dimensional factors of WAMIT non-dimensional outputs (WAMIT User Manual v7,
/// sec. 3.2-3.8 and 5.2). L = ULEN, A = wave amplitude (1 m: values per unit
/// amplitude), nrot = number of rotational indices among the DOFs (0-based
/// index % 6 >= 3):
///
///   added mass      A  = Abar rho L^(3+nrot(i,j))
///   damping         B  = Bbar rho omega L^(3+nrot(i,j))
///   hydrostatics    C  = Cbar rho g L^(2+nrot(i,j))
///   excitation      X  = Xbar rho g A L^(2+nrot(i))
///   mean drift/QTF  F  = Fbar rho g A^2 L^(1+nrot(i))
///   RAO             xi = xibar A / L^nrot(i)
///   mass (.mmx)     M  = (MASS/RHO) rho L^(3+nrot(i,j))
#include <cstddef>

namespace coral::hydro {

/// Density, gravity and length scale used to dimensionalise WAMIT data.
struct WamitScaling {
  double rho = 1025.0;    ///< water density [kg/m^3]
  double g = 9.80665;     ///< gravity [m/s^2]
  double ulen = 1.0;      ///< WAMIT length scale ULEN [m]
};

double added_mass_factor(const WamitScaling& s, size_t i, size_t j);          ///< [kg, kg m, kg m^2]
double damping_factor(const WamitScaling& s, size_t i, size_t j, double omega);  ///< omega [rad/s]
double hydrostatic_factor(const WamitScaling& s, size_t i, size_t j);
double excitation_factor(const WamitScaling& s, size_t i);    ///< per unit amplitude
double second_order_factor(const WamitScaling& s, size_t i);  ///< per unit amplitude squared
double rao_factor(const WamitScaling& s, size_t i);           ///< per unit amplitude

}  // namespace coral::hydro
