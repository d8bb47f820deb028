/*---------------------------------------------------------------------------*\
Description
    Unknown keywords of BFBcoupling's dictionaries are errors: OpenFOAM's lookups
    with defaults read a typo ('dragg', 'Nuselt') as "not given" and the run goes
    on with the default, silently.  checkKeywords refuses every keyword of a
    dictionary that is not in the allowed list (the class's own and, for an
    fvOption or a function object, OpenFOAM's generic ones), naming the file, the
    line, the closest allowed word and all of them.  Header-only: the coupling, the
    fvOptions and the function objects include it.
\*---------------------------------------------------------------------------*/
#ifndef bfbKeywordCheck_H
#define bfbKeywordCheck_H

#include "dictionary.H"
#include "error.H"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace Foam
{
namespace bfb
{

// Keywords every fvOption (fvOption.C, cellSetOption.C) and every function object
// (functionObject.C, timeControlFunctionObject.C) may carry
inline const std::set<std::string>& fvOptionKeywords()
{
    static const std::set<std::string> words =
    {
        "type", "active", "selectionMode", "points", "cellSet", "cellZone", "timeStart",
        "duration", "name"
    };
    return words;
}

inline const std::set<std::string>& functionObjectKeywords()
{
    static const std::set<std::string> words =
    {
        "type", "libs", "log", "region", "enabled", "timeStart", "timeEnd", "executeControl",
        "executeInterval", "writeControl", "writeInterval", "outputControl", "outputInterval",
        "evaluateControl", "evaluateInterval", "writePrecision", "writeToFile", "useUserTime"
    };
    return words;
}

// Levenshtein distance, for "did you mean": a typo is one or two edits away
inline size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
    {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
        {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// FatalIOError (on 'where') for the first keyword of 'dict' outside 'allowed' and
// 'alsoAllowed'.  Keywords starting with '#' (unexpanded directives) and FoamFile
// are skipped.  'owner' names the dictionary in the message ("catalyticMethanation catalyst").
inline void checkKeywords
(
    const dictionary& where,
    const dictionary& dict,
    const std::set<std::string>& allowed,
    const std::set<std::string>& alsoAllowed,
    const std::string& owner,
    const std::string& hint = ""
)
{
    for (const entry& e : dict)
    {
        const std::string key = e.keyword();
        if (key.empty() || key[0] == '#' || key == "FoamFile") continue;
        if (allowed.count(key) || alsoAllowed.count(key)) continue;
        std::string all, closest;
        size_t best = 3;
        for (const std::string& a : allowed)
        {
            all += " " + a;
            const size_t d = editDistance(key, a);
            if (d < best) { best = d; closest = a; }
        }
        FatalIOErrorInFunction(where)
            << owner.c_str() << ": unknown keyword '" << key.c_str() << "' (line "
            << e.startLineNumber() << ")"
            << (closest.empty() ? std::string() : "; did you mean '" + closest + "'?").c_str()
            << nl << "    allowed:" << all.c_str() << nl
            << (hint.empty() ? std::string() : "    " + hint + "\n").c_str()
            << exit(FatalIOError);
    }
}

} // End namespace bfb
} // End namespace Foam

#endif
