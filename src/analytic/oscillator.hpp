// A mass–spring–damper m·x'' + c·x' + k·x = f stepped by its exact solution: the force is held
// constant over each step (zero-order hold) and the state advances by the matrix exponential of
// the linear system. With a constant force the samples equal the continuous closed form to
// rounding, whatever the step, so the analytic suspension has no step-size error to compare
// against ODE's backward Euler.
#pragma once

namespace vde::analytic {

class ExactOscillator {
public:
    // m > 0 (kg), k > 0 (N/m), c >= 0 (N·s/m), step h > 0 (s).
    ExactOscillator(double m, double k, double c, double h);

    void set(double x, double v) { x_ = x; v_ = v; }
    // Advances one step with the force f (N) acting over all of it.
    void step(double f);
    double x() const { return x_; } // m
    double v() const { return v_; } // m/s

private:
    double phi_[2][2]{};  // e^(A h)
    double gamma_[2]{};   // A^-1 (e^(A h) - I) B, the response to a unit held force
    double x_ = 0.0;
    double v_ = 0.0;
};

// The quarter car on its tyre: the sprung corner mass m_s on the spring k_s and damper c_s over
// the wheel's unsprung mass m_u, which stands on the road through the tyre's radial spring k_t and
// damper c_t:
//     m_s·z_s'' = −k_s·(z_s − z_u) − c_s·(z_s' − z_u') + f_s
//     m_u·z_u'' =  k_s·(z_s − z_u) + c_s·(z_s' − z_u') − k_t·z_u − c_t·z_u' + f_u
// with z measured from static equilibrium and the road at 0 (a road input enters as f_u =
// k_t·y + c_t·y'). Stepped exactly for forces held over the step, as ExactOscillator: the state
// advances by e^(A h) and the held forces by ∫e^(A s) ds B, both from one matrix exponential of the
// system augmented with its inputs. The tyre never leaves the road here (a linear model).
class ExactQuarterCar {
public:
    // Masses > 0 (kg), stiffnesses > 0 (N/m), dampings >= 0 (N·s/m), step h > 0 (s).
    ExactQuarterCar(double m_s, double m_u, double k_s, double c_s, double k_t, double c_t, double h);

    void set(double z_s, double v_s, double z_u, double v_u);
    // One step with the forces f_s on the body and f_u on the wheel (N) held over it.
    void step(double f_s, double f_u);
    double body() const { return x_[0]; }        // m
    double body_speed() const { return x_[1]; }  // m/s
    double wheel() const { return x_[2]; }       // m
    double wheel_speed() const { return x_[3]; } // m/s
    // The tyre's force on the wheel above its static value, N.
    double tyre_force() const { return -k_t_ * x_[2] - c_t_ * x_[3]; }

private:
    double phi_[4][4]{};   // e^(A h)
    double gamma_[4][2]{}; // response to unit held forces on body and wheel
    double x_[4]{};
    double k_t_ = 0.0, c_t_ = 0.0;
};

} // namespace vde::analytic
