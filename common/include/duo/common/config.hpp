#pragma once
// Configuration: one declarative field list per config struct (fields.hpp) over one strict
// YAML reader (node.hpp), refusals of one shape (error.hpp).

#include "duo/common/config/codec.hpp"
#include "duo/common/config/error.hpp"
#include "duo/common/config/fields.hpp"
#include "duo/common/config/node.hpp"
#include "duo/common/config/rule.hpp"
