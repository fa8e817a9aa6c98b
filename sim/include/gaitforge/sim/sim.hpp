// The whole public API of gaitforge_sim.
#pragma once

#include "gaitforge/sim/ball.hpp"
#include "gaitforge/sim/ground_truth.hpp"
#include "gaitforge/sim/random.hpp"
#include "gaitforge/sim/robot.hpp"
#include "gaitforge/sim/self_collision.hpp"
#include "gaitforge/sim/sensors.hpp"
#include "gaitforge/sim/vision.hpp"
#include "gaitforge/sim/world.hpp"
