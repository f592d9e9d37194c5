#include "random_model.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace aoplan::reference {

namespace {

const std::vector<std::string> kDirections{"+x", "-x", "+y", "-y", "+z", "-z"};
const std::vector<std::string> kTools{"hex-4", "hex-5", "torx-20"};
const std::vector<std::string> kTypes{"bolt", "screw", "clip", "weld", "glue"};

class Random {
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    // Uniform-enough integer in [lo, hi]; portable (no std::uniform_int_distribution).
    std::size_t between(std::size_t lo, std::size_t hi) {
        return lo + static_cast<std::size_t>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    bool coin(double p) { return static_cast<double>(engine_() >> 11) * 0x1.0p-53 < p; }
    template <class T>
    const T& pick(const std::vector<T>& v) {
        return v[between(0, v.size() - 1)];
    }

private:
    std::mt19937_64 engine_;
};

std::string number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

std::string quoted(const std::string& s) {
    // Appended piece by piece (g++ 12 warns falsely, -Wrestrict, on "\"" + std::string at -O3).
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    out += s;
    out += '"';
    return out;
}

std::string part_id(std::size_t i) {
    std::string out = "p";  // appended, for the same g++ 12 warning as above
    out += std::to_string(i);
    return out;
}

std::string id_list(const std::vector<std::size_t>& parts) {
    std::string out = "[";
    for (std::size_t k = 0; k < parts.size(); ++k) out += (k ? ", " : "") + quoted(part_id(parts[k]));
    return out + "]";
}

std::string string_list(const std::vector<std::string>& v) {
    std::string out = "[";
    for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + quoted(v[k]);
    return out + "]";
}

std::vector<std::size_t> members(std::uint64_t mask, std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; ++i)
        if ((mask >> i) & 1U) out.push_back(i);
    return out;
}

// A random subset of the directions; non-empty unless allowed.
std::vector<std::string> direction_subset(Random& r, double p, bool allow_empty) {
    std::vector<std::string> out;
    for (const std::string& d : kDirections)
        if (r.coin(p)) out.push_back(d);
    if (out.empty() && !allow_empty) out.push_back(r.pick(kDirections));
    return out;
}

// A requirement object body, e.g. {"torque": 4.5, "tools": ["hex-4"]}; "" when empty.
std::string requirement(Random& r, const std::string& quantity, const std::vector<double>& values,
                        double quantity_p) {
    std::vector<std::string> fields;
    if (r.coin(quantity_p)) fields.push_back(quoted(quantity) + ": " + number(r.pick(values)));
    if (r.coin(0.15)) fields.push_back(quoted("force") + ": " + number(r.pick(std::vector<double>{10, 20})));
    std::vector<std::string> tools;
    for (const std::string& t : kTools)
        if (r.coin(0.25)) tools.push_back(t);
    if (!tools.empty()) fields.push_back(quoted("tools") + ": " + string_list(tools));
    if (fields.empty()) return "";
    std::string out = "{";
    for (std::size_t k = 0; k < fields.size(); ++k) out += (k ? ", " : "") + fields[k];
    return out + "}";
}

// {"disassembly": {...}, "assembly": {...}} with each mode present at random; "" when empty.
std::string per_mode(Random& r, const std::string& quantity, const std::vector<double>& values) {
    std::vector<std::string> fields;
    for (const char* mode : {"disassembly", "assembly"}) {
        if (!r.coin(0.6)) continue;
        const std::string body = requirement(r, quantity, values, 0.7);
        if (!body.empty()) fields.push_back(quoted(mode) + ": " + body);
    }
    if (fields.empty()) return "";
    std::string out = "{";
    for (std::size_t k = 0; k < fields.size(); ++k) out += (k ? ", " : "") + fields[k];
    return out + "}";
}

// A random subset of {0..n-1} with a size in [lo, hi].
std::uint64_t random_subset(Random& r, std::size_t n, std::size_t lo, std::size_t hi) {
    const std::size_t size = r.between(lo, hi);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[r.between(0, i - 1)]);
    std::uint64_t mask = 0;
    for (std::size_t k = 0; k < size; ++k) mask |= std::uint64_t{1} << order[k];
    return mask;
}

// {"disassembly": s, "assembly": s}, each mode present at random, whole seconds in [0, max];
// "" when neither is drawn.
std::string mode_seconds(Random& t, std::size_t max) {
    std::vector<std::string> fields;
    for (const char* mode : {"disassembly", "assembly"})
        if (t.coin(0.75)) fields.push_back(quoted(mode) + ": " + std::to_string(t.between(0, max)));
    if (fields.empty()) return "";
    std::string out = "{";
    for (std::size_t k = 0; k < fields.size(); ++k) out += (k ? ", " : "") + fields[k];
    return out + "}";
}

std::string join(const std::vector<std::string>& items, const std::string& indent) {
    std::string out = "[";
    for (std::size_t k = 0; k < items.size(); ++k) out += (k ? ",\n" : "\n") + indent + items[k];
    return out + (items.empty() ? "]" : "\n  ]");
}

}  // namespace

std::string random_model_json(std::uint64_t seed, const RandomModelOptions& o) {
    Random r(seed);
    // Costs come from a generator of their own, so that a model with them is otherwise the same.
    Random times(seed ^ 0x9e3779b97f4a7c15ULL);
    Random physics(seed ^ 0xd1b54a32d192ed03ULL);  // DESIGN §11 keys: their own stream, as times
    Random kinds(seed ^ 0x94d049bb133111ebULL);    // DESIGN §12 keys: their own stream too
    const std::size_t lo = std::max<std::size_t>(o.min_parts, 2);
    const std::size_t n = r.between(lo, std::max(lo, o.max_parts));

    // DESIGN §12: consumable parts and part types.
    std::vector<std::size_t> consumables;
    if (kinds.coin(o.consumable_probability)) {
        const std::size_t count = n >= 3 && kinds.coin(o.two_consumables_probability) ? 2 : 1;
        consumables = members(random_subset(kinds, n, count, count), n);
    }
    std::vector<std::string> type_of(n);
    std::vector<std::string> types;  // in use
    // Two of the other types, on the parts without one yet.
    auto type_some = [&](const std::string& type, std::size_t hi) {
        std::vector<std::size_t> rest;
        for (std::size_t i = 0; i < n; ++i)
            if (type_of[i].empty()) rest.push_back(i);
        if (rest.size() < 2) return;
        const std::uint64_t chosen = random_subset(kinds, rest.size(), 2, std::min(hi, rest.size()));
        for (std::size_t k : members(chosen, rest.size())) type_of[rest[k]] = type;
        types.push_back(type);
    };
    if (consumables.size() == 2 && kinds.coin(o.part_type_probability)) {
        for (std::size_t c : consumables) type_of[c] = "seal";
        types.push_back("seal");
    }
    if (kinds.coin(o.part_type_probability)) {
        type_some("cell", 3);
        if (kinds.coin(o.part_type_probability / 2)) type_some("leg", 2);
    }
    std::vector<std::pair<std::string, std::string>> keys;  // in output order

    keys.emplace_back("name", quoted("random model " + std::to_string(seed)));

    if (r.coin(o.explicit_directions_probability)) {
        keys.emplace_back("directions",
                          "{\"+x\": [1, 0, 0], \"-x\": [-1, 0, 0], \"+y\": [0, 1, 0], \"-y\": [0, -1, 0], "
                          "\"+z\": [0, 0, 1], \"-z\": [0, 0, -1]}");
    }

    std::vector<std::string> parts;
    for (std::size_t i = 0; i < n; ++i) {
        std::string p = "{\"id\": " + quoted(part_id(i)) + ", \"name\": " + quoted("part " + std::to_string(i));
        if (!type_of[i].empty()) p += ", \"type\": " + quoted(type_of[i]);
        if (std::find(consumables.begin(), consumables.end(), i) != consumables.end()) p += ", \"consumable\": true";
        parts.push_back(p + "}");
    }
    keys.emplace_back("parts", join(parts, "    "));

    // Contacts: a random spanning tree, perhaps less one edge, plus extra pairs.
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 1; i < n; ++i) pairs.insert({r.between(0, i - 1), i});
    if (r.coin(o.disconnect_probability) && !pairs.empty()) {
        auto it = pairs.begin();
        std::advance(it, static_cast<long>(r.between(0, pairs.size() - 1)));
        pairs.erase(it);
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            if (pairs.count({i, j}) == 0 && r.coin(o.extra_contact_probability)) pairs.insert({i, j});
    std::vector<std::string> contacts;
    // (i, j) -> the directions along which i may leave j, for the contacts that say.
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::string>> free_of;
    for (auto [i, j] : pairs) {
        if (r.coin(0.5)) std::swap(i, j);
        std::string c = "{\"parts\": [" + quoted(part_id(i)) + ", " + quoted(part_id(j)) + "]";
        if (r.coin(o.free_probability)) {
            const std::vector<std::string> free = direction_subset(r, 0.35, o.allow_empty_free);
            c += ", \"free\": " + string_list(free);
            free_of[{i, j}] = free;
            for (const std::string& d : free) free_of[{j, i}].push_back((d[0] == '+' ? "-" : "+") + d.substr(1));
        }
        contacts.push_back(c + "}");
    }
    keys.emplace_back("contacts", join(contacts, "    "));

    // Blocking: distinct (part, by) pairs, part != by.
    std::vector<std::string> blocking;
    std::set<std::pair<std::size_t, std::size_t>> blocking_pairs;
    const std::size_t nb = r.between(0, o.max_blocking);
    for (std::size_t k = 0; k < nb; ++k) {
        const std::size_t part = r.between(0, n - 1);
        const std::size_t by = (part + r.between(1, n - 1)) % n;
        if (!blocking_pairs.insert({part, by}).second) continue;
        // Never along a direction a contact of the pair leaves free: the loader refuses that
        // contradiction. Filtered after drawing, so the rest of the model is drawn as before.
        std::vector<std::string> directions = direction_subset(r, 0.3, false);
        if (auto f = free_of.find({part, by}); f != free_of.end())
            std::erase_if(directions, [&](const std::string& d) {
                return std::find(f->second.begin(), f->second.end(), d) != f->second.end();
            });
        if (directions.empty()) continue;
        blocking.push_back("{\"part\": " + quoted(part_id(part)) + ", \"by\": " + quoted(part_id(by)) +
                           ", \"directions\": " + string_list(directions) + "}");
    }
    if (!blocking.empty() || r.coin(0.3)) keys.emplace_back("blocking", join(blocking, "    "));

    // Attachments of 2 or 3 parts.
    std::vector<std::string> attachments;
    std::set<std::string> single_use_types;
    const std::size_t na = r.between(0, o.max_attachments);
    for (std::size_t k = 0; k < na; ++k) {
        const std::size_t size = n >= 3 && r.coin(0.35) ? 3 : 2;
        const std::vector<std::size_t> ps = members(random_subset(r, n, size, size), n);
        const std::string type = r.pick(kTypes);
        std::string a = "{\"id\": " + quoted("f" + std::to_string(k)) + ", \"type\": " + quoted(type) +
                        ", \"parts\": " + id_list(ps);
        const bool permanent = r.coin(o.permanent_probability);
        if (permanent)
            a += ", \"permanent\": true";
        else if (r.coin(0.3))
            a += ", \"permanent\": false";
        if (!permanent && kinds.coin(o.single_use_probability)) {
            a += ", \"single_use\": true";
            single_use_types.insert(type);
        }
        const std::string req = per_mode(r, "torque", {1, 2.5, 4, 4.5, 6});
        if (!req.empty()) a += ", \"requires\": " + req;
        if (o.costs && times.coin(0.7)) {
            const std::string time = mode_seconds(times, 4);
            if (!time.empty()) a += ", \"time\": " + time;
        }
        if (n > size && physics.coin(o.cover_probability)) {
            std::uint64_t own = 0;
            for (std::size_t p : ps) own |= std::uint64_t{1} << p;
            const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
            std::uint64_t cover = 0;
            while (cover == 0)
                for (std::size_t i = 0; i < n; ++i)
                    if ((own >> i & 1) == 0 && physics.coin(0.4)) cover |= std::uint64_t{1} << i;
            a += ", \"covered_by\": " + id_list(members(cover & all, n));
        }
        attachments.push_back(a + "}");
    }
    if (!attachments.empty()) keys.emplace_back("attachments", join(attachments, "    "));

    // Task annotations: disjoint non-empty sides, each unordered split at most once.
    std::vector<std::string> tasks;
    std::set<std::pair<std::uint64_t, std::uint64_t>> splits;
    const std::size_t nt = r.between(0, o.max_task_annotations);
    for (std::size_t k = 0; k < nt; ++k) {
        const std::uint64_t s = random_subset(r, n, 2, n);
        const std::vector<std::size_t> ms = members(s, n);
        std::uint64_t first = 0;
        while (first == 0 || first == s) {
            first = 0;
            for (std::size_t i : ms)
                if (r.coin(0.5)) first |= std::uint64_t{1} << i;
        }
        const std::uint64_t second = s & ~first;
        if (!splits.insert({std::min(first, second), std::max(first, second)}).second) continue;
        std::string t = "{\"split\": [" + id_list(members(first, n)) + ", " + id_list(members(second, n)) + "]";
        const std::size_t kind = r.between(0, 3);  // false, true, requires only, true + requires
        if (kind == 0) t += ", \"feasible\": false";
        if (kind == 1 || kind == 3) t += ", \"feasible\": true";
        if (kind >= 2) {
            std::string req = per_mode(r, "gripper_opening", {100, 200, 300});
            if (req.empty()) req = "{\"disassembly\": {\"gripper_opening\": 200}}";
            t += ", \"requires\": " + req;
        }
        if (o.costs && times.coin(0.6)) {
            const std::string time = mode_seconds(times, 4);
            if (!time.empty()) t += ", \"time\": " + time;
        }
        tasks.push_back(t + "}");
    }
    if (!tasks.empty()) keys.emplace_back("tasks", join(tasks, "    "));

    // Unstable sets: never a single part, never the whole product.
    if (n >= 3) {
        std::vector<std::string> unstable;
        std::set<std::uint64_t> seen;
        const std::size_t nu = r.between(0, o.max_unstable);
        for (std::size_t k = 0; k < nu; ++k) {
            const std::uint64_t s = random_subset(r, n, 2, n - 1);
            if (seen.insert(s).second) unstable.push_back(id_list(members(s, n)));
        }
        if (!unstable.empty()) keys.emplace_back("unstable", join(unstable, "    "));
    }

    std::vector<std::size_t> spares;
    for (std::size_t i = 0; i < n; ++i)
        if (r.coin(o.spare_probability)) spares.push_back(i);
    std::vector<std::string> spare_names;  // ids, then types
    for (std::size_t i : spares)
        if (type_of[i] != "seal" || kinds.coin(0.3)) spare_names.push_back(part_id(i));  // seals mostly by type
    for (const std::string& t : types)
        if (kinds.coin(o.type_spare_probability)) spare_names.push_back(t);
    if (!spare_names.empty()) keys.emplace_back("spares", string_list(spare_names));

    // The stock counts every name of `spares` (the loader demands it), and perhaps more kinds.
    if (kinds.coin(o.stock_probability)) {
        std::vector<std::string> stocked = spare_names;
        auto listed = [&](const std::string& name) { return std::find(stocked.begin(), stocked.end(), name) != stocked.end(); };
        for (std::size_t c : consumables)
            if (!listed(part_id(c)) && kinds.coin(type_of[c].empty() ? 0.6 : 0.2)) stocked.push_back(part_id(c));
        for (const std::string& t : types)
            if (!listed(t) && kinds.coin(0.3)) stocked.push_back(t);
        for (const std::string& t : single_use_types)
            if (kinds.coin(0.85)) stocked.push_back(t);
        std::string stock = "{";
        for (std::size_t k = 0; k < stocked.size(); ++k)
            stock += (k ? ", " : "") + quoted(stocked[k]) + ": " + std::to_string(kinds.between(0, 2));
        keys.emplace_back("stock", stock + "}");
    }

    std::vector<std::string> modules;
    std::set<std::uint64_t> seen_modules;
    const std::size_t nm = r.between(0, o.max_spare_modules);
    for (std::size_t k = 0; k < nm; ++k) {
        const std::uint64_t s = random_subset(r, n, 2, n);
        if (seen_modules.insert(s).second) modules.push_back(id_list(members(s, n)));
    }
    if (!modules.empty()) keys.emplace_back("spare_modules", join(modules, "    "));

    if (r.coin(o.resources_probability)) {
        std::string res = "{\"torque\": " + number(r.pick(std::vector<double>{2, 4, 5, 10}));
        if (r.coin(0.7)) res += ", \"gripper_opening\": " + number(r.pick(std::vector<double>{150, 250, 400}));
        if (r.coin(0.4)) res += ", \"force\": " + number(r.pick(std::vector<double>{15, 30}));
        std::vector<std::string> tools;
        for (const std::string& t : kTools)
            if (r.coin(0.6)) tools.push_back(t);
        res += ", \"tools\": " + string_list(tools) + "}";
        keys.emplace_back("resources", res);
    }

    if (physics.coin(o.gravity_probability)) {
        keys.emplace_back("gravity", quoted(physics.pick(std::vector<std::string>{"+x", "-x", "+y", "-y", "+z", "-z"})));
        if (physics.coin(o.fixture_probability)) keys.emplace_back("fixture", quoted(part_id(physics.between(0, n - 1))));
    }

    if (o.costs && times.coin(0.9)) {
        std::vector<std::string> fields;
        const std::string task = mode_seconds(times, 3);
        if (!task.empty()) fields.push_back("\"task\": " + task);
        for (const char* name : {"replace", "tool_change", "direction_change"})
            if (times.coin(0.8)) fields.push_back(quoted(name) + ": " + std::to_string(times.between(0, 4)));
        std::string costs = "{";
        for (std::size_t k = 0; k < fields.size(); ++k) costs += (k ? ", " : "") + fields[k];
        keys.emplace_back("costs", costs + "}");
    }

    std::string out = "{\n";
    for (std::size_t k = 0; k < keys.size(); ++k)
        out += "  " + quoted(keys[k].first) + ": " + keys[k].second + (k + 1 < keys.size() ? ",\n" : "\n");
    return out + "}\n";
}

}  // namespace aoplan::reference
