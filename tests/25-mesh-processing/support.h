#pragma once
#include "cg/testing.h"
#include "mesh_processing.h"
#include <gtest/gtest.h>
