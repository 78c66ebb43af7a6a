// What every built-in vehicle takes from the paper's Table 1 as it stands:
// body, road load, wheel and gearbox, plus the choices the paper leaves open
// for them (final drive, accessory load), each a named assumption.
#pragma once

#include "model/vehicles/vehicle.hpp"

namespace hevdp {

// The battery's constant electrical load (the assumption is recorded by table1_chassis()).
constexpr double kTable1AccessoryPower_W = 0.0;

// The e-machine's ratings in Table 1, which both built-in e-machines meet.
constexpr double kTable1EmRatedPower_W = 30e3;
constexpr double kTable1EmMaxTorque_Nm = 200.0;

// A vehicle with body, transmission and their assumptions set; name,
// description, engine, e-machine and battery (with kTable1AccessoryPower_W)
// are the caller's.
Vehicle table1_chassis();

}  // namespace hevdp
