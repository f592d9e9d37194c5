#pragma once
// Everything of the core library (aoplan::aoplan) in one include: the pipeline of
// docs/ARCHITECTURE.md, stage by stage. The importers (aoplan::import) have their own headers in
// aoplan/import/, left out here so that a user of the core needs neither FCL nor assimp.

#include "aoplan/deadline.hpp"
#include "aoplan/errors.hpp"
#include "aoplan/version.hpp"

#include "aoplan/model/model.hpp"
#include "aoplan/model/part_lookup.hpp"
#include "aoplan/model/part_set.hpp"
#include "aoplan/model/requirement.hpp"
#include "aoplan/model/suggest.hpp"

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/graph_settings.hpp"
#include "aoplan/feasibility/model_check.hpp"
#include "aoplan/feasibility/pieces.hpp"

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/graph/split_enumerator.hpp"

#include "aoplan/search/diagnosis.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/plan_counts.hpp"
#include "aoplan/search/solution_tree.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "aoplan/search/tree_ranker.hpp"

#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"

#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/repair/sequence_search.hpp"

#include "aoplan/io/documents.hpp"
#include "aoplan/io/dot_writer.hpp"
#include "aoplan/io/html_text.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/jsonl_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/session_json.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/io/text_writer.hpp"

#include "aoplan/report/mesh_thinning.hpp"
#include "aoplan/report/report_writer.hpp"
