// The readers of the printed deck's cards, one per group, shared by deck_import.cpp (the driver
// and cards A, B and G), deck_functions.cpp (cards E and F.1) and deck_time_zero.cpp (the
// program's MAIN3D printout). Each starts at the line of its heading and returns the line after
// the last it read.
#pragma once

#include "pipeline/deck/deck_import.hpp"

#include <map>

namespace cvs::deck {

struct DeckFunction {
  int number = 0;
  std::string title; // as printed
  std::string key;   // its name in the case's "functions"
};

struct ImportState {
  PrintedDeck& deck;
  ImportedDeck& imported;
  nlohmann::ordered_json& json; // imported.case_json
  std::vector<std::string> segment_names;
  std::vector<std::string> joint_names;
  std::vector<std::string> plane_names;
  std::map<int, DeckFunction> functions;
  std::vector<std::string> notes; // which card went where
  int declared_segments = 0, declared_joints = 0, occupant_line = -1; // card B.1
};

// "lines a-b" of the deck for notes.
std::string line_span(const PrintedDeck& deck, int first, int last);
// A printed name made a case key: lower case, runs of other characters as one '_'.
std::string key_of(std::string_view printed);

int read_function(ImportState& state, int index);
int read_contacts(ImportState& state, int index);
int read_time_zero(ImportState& state, int index);

} // namespace cvs::deck
