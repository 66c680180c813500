#include "motor/MotorFile.h"
#include "motor/MotorLibrary.h"
#include "motor/ResolveMotor.h"
#include "motor/TextScan.h"
#include "util/RelativePath.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace loft {

using namespace motortext;

namespace {

bool looksLikePath(const std::string& s)
{
    if (s.find('/') != std::string::npos || s.find('\\') != std::string::npos)
        return true;
    const auto dot = s.find_last_of('.');
    if (dot == std::string::npos)
        return false;
    const std::string ext = lower(s.substr(dot + 1));
    return ext == "eng" || ext == "rse" || ext == "csv" || ext == "zip" || ext == "xml" || ext == "txt";
}

bool isFile(const std::string& p)
{
    std::error_code ec;
    return !p.empty() && fs::is_regular_file(p, ec);
}

std::string listIds(const std::vector<const Motor*>& motors)
{
    std::string out;
    for (const Motor* m : motors)
        out += (out.empty() ? "" : ", ") + m->id();
    return out;
}

Motor fromFile(const std::string& path, const std::string& selector)
{
    MotorLibrary lib;
    lib.load(path);
    if (!selector.empty()) {
        if (const Motor* m = lib.find(selector))
            return *m;
        throw InputError({path, 0, "motor designation"}, "no motor '" + selector + "' in the file; it holds "
                                                 + std::to_string(lib.motors().size()) + " motors, closest: "
                                                 + listIds(lib.closest(selector)));
    }
    const auto& all = lib.motors();
    for (const Motor& m : all)
        if (m.id() != all.front().id())
            throw InputError({path, 0, "motor designation"}, "the file holds " + std::to_string(all.size())
                                                     + " different motors; pick one with '" + path
                                                     + "#DESIGNATION'");
    return all.front();
}

// A library id, or "id@source": the one curve of that source among the id's
// (MotorLibrary::referenceOf), so that the curve a user chose among duplicates is kept.
Motor fromLibrary(const std::string& id)
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    const auto at = id.rfind('@');
    if (at != std::string::npos) {
        const std::vector<const Motor*> exact = lib.findReference(id);
        if (!exact.empty())
            return *exact.front();
        const std::vector<const Motor*> same = lib.findAll(id.substr(0, at));
        std::string sources;
        for (const Motor* m : same)
            sources += (sources.empty() ? "" : ", ") + MotorLibrary::sourceKey(*m);
        throw InputError({"", 0, "motor designation"},
                         "no curve of '" + id.substr(0, at) + "' from '" + id.substr(at + 1) + "' in the library"
                             + (same.empty() ? std::string() : "; its curves: " + sources));
    }
    if (const Motor* m = lib.find(id))
        return *m;
    if (lib.motors().empty()) {
        std::string why = lib.warnings().empty() ? "" : ": " + lib.warnings().front().text();
        throw InputError({"", 0, "motor designation"}, "'" + id + "' is not a file and the motor library is empty" + why);
    }
    throw InputError({"", 0, "motor designation"}, "no motor '" + id + "' in the library (" + std::to_string(lib.motors().size())
                                           + " motors); closest: " + listIds(lib.closest(id)));
}

} // namespace

Motor resolveMotor(const std::string& fileOrIdText)
{
    const std::string fileOrId(trim(fileOrIdText));
    if (fileOrId.empty())
        throw InputError({"", 0, "motor designation"}, "no motor given");
    if (isFile(fileOrId))
        return fromFile(fileOrId, "");
    const auto hash = fileOrId.rfind('#');
    if (hash != std::string::npos && isFile(fileOrId.substr(0, hash)))
        return fromFile(fileOrId.substr(0, hash), fileOrId.substr(hash + 1));
    if (fileOrId.rfind('@') != std::string::npos)
        return fromLibrary(fileOrId);
    if (looksLikePath(fileOrId))
        throw InputError({fileOrId, 0, "file"}, "no such motor file");
    return fromLibrary(fileOrId);
}

std::optional<MotorFileReference> motorFileOf(const std::string& refText, const std::string& designPath)
{
    const std::string ref(trim(refText));
    if (ref.empty())
        return std::nullopt;
    if (isFile(resolveBeside(ref, designPath)))
        return MotorFileReference{ref, ""};
    const auto hash = ref.rfind('#');
    const std::string filePart = hash == std::string::npos ? ref : ref.substr(0, hash);
    const std::string designation = hash == std::string::npos ? std::string() : ref.substr(hash + 1);
    if (hash != std::string::npos && isFile(resolveBeside(filePart, designPath)))
        return MotorFileReference{filePart, designation};
    if (ref.rfind('@') != std::string::npos || !looksLikePath(filePart))
        return std::nullopt;  // a library id ("id@source" included)
    return MotorFileReference{filePart, designation};
}

Motor resolveMotorReference(const std::string& refText, const std::string& designPath)
{
    const std::string ref(trim(refText));
    if (ref.empty())
        throw InputError({designPath, 0, "motor"}, "no motor given");
    const std::optional<MotorFileReference> named = motorFileOf(ref, designPath);
    if (!named)
        return fromLibrary(ref);
    const std::string file = resolveBeside(named->file, designPath);
    if (isFile(file))
        return fromFile(file, named->designation);
    throw InputError({designPath, 0, "motor"},
                     "no motor file '" + file + "'"
                         + (designPath.empty() ? "" : " (a motor file is looked for beside the design)"));
}

} // namespace loft
