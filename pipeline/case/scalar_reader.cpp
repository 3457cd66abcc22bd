#include "pipeline/case/scalar_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <map>
#include <string>
#include <utility>

namespace cvs {

std::vector<ScalarRequest> read_scalars(const JsonValue& value, const Model& model) {
  const std::vector<JsonValue> items = value.elements();
  std::map<std::string, std::string> engine_names; // scalar -> what writes it
  for (const auto& contact : model.contacts)
    engine_names[contact.name + ".time_of_first_contact"] = "the first-contact time of contact " + in_quotes(contact.name);
  // Every case scalar's name by position, for forward references.
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const JsonObject object = items[i].object();
    const JsonValue name = object.at("name");
    const std::string text = name.text();
    if (text.empty() || text == "." || text.find('/') != std::string::npos)
      name.fail("expected a non-empty name without '/'");
    if (const auto engine = engine_names.find(text); engine != engine_names.end())
      name.fail("scalar name " + in_quotes(text) + " is taken by " + engine->second);
    if (!position.emplace(text, i).second) name.fail("duplicate scalar name");
  }

  const double end_time = model.solver.end_time;
  std::vector<ScalarRequest> requests;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const JsonObject object = items[i].object();
    check_keys_and_notes(object, {"name", "channel", "statistic", "from", "to", "at", "description", "notes"});
    ScalarRequest request;
    request.name = object.text("name");
    const JsonValue channel = object.at("channel");
    request.channel = channel.text();
    if (request.channel.empty()) channel.fail("expected a channel name");
    request.statistic = scalar_statistic(object.at("statistic").choice(scalar_statistic_names()));
    request.description = object.text_or("description", "");

    // A time in the case's time units within the run, or the name of a scalar written before this one.
    auto read_time = [&](const JsonValue& time) {
      if (time.raw().is_number()) {
        const double seconds = time.quantity(Dimension::time);
        if (!(seconds >= 0.0 && seconds <= end_time * (1.0 + 1e-12)))
          time.fail("expected a time within the run (0 to the solver's end_time)");
        return ScalarTime::at_seconds(seconds);
      }
      if (!time.raw().is_string()) time.fail("expected a time (a number) or the name of a scalar");
      const std::string name = time.text();
      if (name == request.name) time.fail("a scalar cannot refer to itself");
      if (const auto later = position.find(name); later != position.end() && later->second > i)
        time.fail("scalar " + in_quotes(name) + " comes later in \"scalars\" (/scalars/" + std::to_string(later->second) +
                  "); scalars are computed in order");
      return ScalarTime::of_scalar(name);
    };
    if (request.statistic == ScalarRequest::Statistic::value_at) {
      for (const char* key : {"from", "to"})
        if (auto window = object.find(key))
          window->fail(std::string("\"") + key + "\" sets a window; statistic value_at takes only \"at\"");
      request.at = read_time(object.at("at"));
    } else {
      if (auto at = object.find("at"))
        at->fail("\"at\" is only for statistic value_at (a window is \"from\" and \"to\")");
      if (auto from = object.find("from")) request.from = read_time(*from);
      if (auto to = object.find("to")) {
        request.to = read_time(*to);
        if (request.from.kind == ScalarTime::Kind::seconds && request.to.kind == ScalarTime::Kind::seconds &&
            request.to.seconds < request.from.seconds)
          to->fail("the window ends before it starts (\"from\" is later)");
      }
    }
    requests.push_back(std::move(request));
  }
  return requests;
}

} // namespace cvs
