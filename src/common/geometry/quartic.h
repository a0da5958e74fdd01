// Closed-form real roots of cubics and quartics, in double: Cardano's formula (the trigonometric form
// when all three roots are real) and Ferrari's reduction of the quartic to a resolvent cubic and two
// quadratics. Exact in exact arithmetic; in double the depressing shift and the resolvent cancel, so roots
// near a double root or of a badly scaled quartic lose many digits: the torus's "closed-form" root finder
// shows by how much (docs/analytic_surfaces.md).
#pragma once

namespace rastray::geometry {

// Real roots of x^3 + a x^2 + b x + c, ascending, into roots[0..2]; returns their number (1 or 3).
int cubic_roots_closed_form(double a, double b, double c, double* roots);
// Real roots of c[0] + c[1] x + ... + c[4] x^4 (c[4] != 0), ascending, into roots[0..3]; their number.
int quartic_roots_closed_form(const double* c, double* roots);

}  // namespace rastray::geometry
