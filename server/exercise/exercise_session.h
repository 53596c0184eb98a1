#pragma once
/// The exercise of the loaded scenario: which boat runs which drill, the
/// scoreboard (one entry per boat and drill, the latest attempt) and touches
/// between hulls, buoys and vessels (from the physics). Pure: the loop passes the boats each
/// update; what happened comes back as news for the event log. No clock, no I/O.
///
/// Contacts come from the physics (physics/contacts.h: one report per contact
/// episode, debounced there); they are counted in the boat's running drill
/// and reported here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exercise/drill.h"
#include "exercise/scoring.h"

namespace cox::exercise {

/// A hull's outline seen from above: a rectangle along its heading.
struct Outline {
  double cx_m{0}, cy_m{0};       ///< world centre
  double heading_deg{0};         ///< nautical
  double half_length_m{3.1}, half_beam_m{1.25};
};

struct BoatInput {
  uint32_t id{0};
  std::string name;
  std::string trainee;           ///< identity at the helm ("" = nobody)
  Outline outline;
  double vx_mps{0}, vy_mps{0};   ///< world velocity (east, north)
  double speed_kn{0}, throttle{0}, helm_deg{0};
};

/// One contact episode of a boat, as the physics reported it.
struct ContactInput {
  uint32_t boat{0};
  std::string boat_name;
  int kind{0};                   ///< 0 buoy, 1 boat, 2 vessel
  std::string other_name;
  double relative_speed_mps{0};  ///< peak closing speed
  double impulse_ns{0};
  double peak_force_n{0};
  double t_s{0};                 ///< onset
};

struct BoardEntry {
  uint32_t boat{0};
  std::string boat_name;
  std::string trainee;           ///< who held the helm when the clock started
  uint32_t attempt{1};           ///< 1 for the first run of this drill by this boat
  DrillRun run;
};

struct ExerciseNews {
  uint32_t boat{0};
  std::string what;              ///< "gate passed", "buoy contact", "drill finished", ...
  std::string text;              ///< for people: who, what, where, how fast
  double t_s{0};
  double relative_speed_mps{0};  ///< contacts
  double impulse_ns{0};          ///< contacts
  double peak_force_n{0};        ///< contacts
  std::string other;             ///< contacts: the buoy, boat or vessel touched
  int entry{-1};                 ///< scoreboard entry it concerns at the time (-1 = none)
  std::optional<BoardEntry> ended;  ///< a drill's end: the entry as it ended (the board may change after)
};

class ExerciseSession {
 public:
  /// A new scenario: its exercise (none = no drills) and course; clears the board.
  void Load(std::optional<Exercise> exercise, const course::Course& course);
  const std::optional<Exercise>& exercise() const { return exercise_; }

  /// Starts `drill` for `boats` at sim time t_s (a boat running another drill
  /// stops it first). Returns "" or why not (no such drill).
  std::string Start(const std::string& drill, const std::vector<BoatInput>& boats, double t_s,
                    std::vector<ExerciseNews>* news);
  /// Stops the runs of these boats (empty = every boat). Returns how many stopped.
  int Stop(const std::vector<uint32_t>& boats, double t_s, std::vector<ExerciseNews>* news);
  /// A boat was reset (moved): its track restarts, crossing nothing.
  void BoatReset(uint32_t boat);
  /// A boat left the world: its run stops (the board keeps it).
  void BoatRemoved(uint32_t boat, double t_s, std::vector<ExerciseNews>* news);

  /// A contact episode of a boat: news, and a touch in its running drill.
  void Contact(const ContactInput& c, std::vector<ExerciseNews>* news);
  /// One update: every running drill samples its boat.
  void Update(double t_s, const std::vector<BoatInput>& boats, std::vector<ExerciseNews>* news);

  const std::vector<BoardEntry>& board() const { return board_; }
  /// Bumped whenever the board changes shape (entries added); clients redraw.
  uint32_t revision() const { return revision_; }

 private:
  int ActiveEntry(uint32_t boat) const;
  void RunNews(int entry, const std::vector<DrillNews>& dn, std::vector<ExerciseNews>* news);
  std::optional<Exercise> exercise_;
  course::Course course_;
  std::vector<BoardEntry> board_;
  std::vector<DrillNews> scratch_;
  uint32_t revision_{0};
};

}  // namespace cox::exercise
