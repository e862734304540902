// The script's events in words, so that feedback says "after pressing UP 3 times" and not only
// "between captures initial and moved_up".
#include "harness/grade/criteria.h"

namespace glgrade::grade {

namespace {

std::string key_name(const script::Key& k) {
  if (k.name.size() == 1) return "'" + k.name + "'";
  return k.name;
}

Text describe_step(const script::Step& step) {
  if (const auto* k = std::get_if<script::Key>(&step)) {
    const std::string n = key_name(*k);
    if (k->repeat == 1) return {"apăsarea tastei " + n, "pressing " + n};
    return {"apăsarea tastei " + n + " de " + std::to_string(k->repeat) + " ori",
            "pressing " + n + " " + std::to_string(k->repeat) + " times"};
  }
  if (const auto* m = std::get_if<script::Mouse>(&step)) {
    if (!m->down) return {};  // the click is told once, at its press
    const std::string b = script::button_name(m->button);
    const std::string ro_b = b == "left" ? "stâng" : b == "right" ? "drept" : "din mijloc";
    return {"un clic cu butonul " + ro_b + " al mouse-ului", "a " + b + " mouse click"};
  }
  if (const auto* d = std::get_if<script::Drag>(&step)) {
    const std::string b = script::button_name(d->button);
    const std::string ro_b = b == "left" ? "stâng" : b == "right" ? "drept" : "din mijloc";
    return {"o tragere cu butonul " + ro_b, "a drag with the " + b + " button"};
  }
  if (const auto* i = std::get_if<script::Idle>(&step)) {
    if (i->calls == 1) return {"un apel al funcției idle", "one call of the idle function"};
    return {std::to_string(i->calls) + " apeluri ale funcției idle",
            std::to_string(i->calls) + " calls of the idle function"};
  }
  if (const auto* w = std::get_if<script::Wait>(&step))
    return {num(w->ms, Lang::ro) + " ms de animație", num(w->ms, Lang::en) + " ms of animation"};
  if (const auto* r = std::get_if<script::Resize>(&step)) {
    const std::string size = std::to_string(r->width) + "×" + std::to_string(r->height);
    return {"redimensionarea ferestrei la " + size, "resizing the window to " + size};
  }
  return {};
}

}  // namespace

Text steps_between(const Rubric& rubric, const std::string& from, const std::string& to) {
  const int sa = rubric.scenario_of(from), sb = rubric.scenario_of(to);
  if (sa < 0 || sa != sb) return {};
  const auto& steps = rubric.scenarios[sa].script.steps;
  int ia = -1, ib = -1;
  for (int i = 0; i < static_cast<int>(steps.size()); ++i)
    if (const auto* c = std::get_if<script::Capture>(&steps[i])) {
      if (c->name == from) ia = i;
      if (c->name == to) ib = i;
    }
  if (ia < 0 || ib <= ia) return {};
  // Repeated steps are told once with their count: "a left mouse click (2 times)", not "a left
  // mouse click, a left mouse click".
  Text t, last;
  int times = 0;
  auto flush = [&] {
    if (times == 0) return;
    Text said = last;
    if (times > 1) {
      said.ro += " (de " + std::to_string(times) + " ori)";
      said.en += " (" + std::to_string(times) + " times)";
    }
    t = Text::join(t, said, ", ");
  };
  for (int i = ia + 1; i < ib; ++i) {
    const Text d = describe_step(steps[i]);
    if (d.empty()) continue;
    if (times > 0 && d.ro == last.ro && d.en == last.en) {
      ++times;
      continue;
    }
    flush();
    last = d;
    times = 1;
  }
  flush();
  return t;
}

}  // namespace glgrade::grade
