// SPDX-License-Identifier: MIT
// Umbrella of gouge::lammps: decks, data files, tables, logs and the import into gouge::experiments.
#pragma once

#include "gouge/lammps/data_file.hpp"
#include "gouge/lammps/deck.hpp"
#include "gouge/lammps/errors.hpp"
#include "gouge/lammps/import.hpp"
#include "gouge/lammps/log.hpp"
#include "gouge/lammps/readme.hpp"
#include "gouge/lammps/table.hpp"
