#include "bedStatistics.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"

extern "C"
{
#include "bfbBedProfile.h"
}

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedStatistics, 0);
    addToRunTimeSelectionTable(functionObject, bedStatistics, dictionary);
}
}


void Foam::functionObjects::bedStatistics::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Bed statistics of " + fieldName_);
    writeHeaderValue(os, "threshold", threshold_);
    writeHeaderValue(os, "surface", word(surfaceFromTop_ ? "top" : "first"));
    writeHeaderValue(os, "direction", direction_);
    writeCommented(os, "Time");
    writeTabbed(os, "min(" + fieldName_ + ")");
    writeTabbed(os, "max(" + fieldName_ + ")");
    writeTabbed(os, "volMean(" + fieldName_ + ")");
    writeTabbed(os, "bedHeight");
    os  << endl;
}


Foam::functionObjects::bedStatistics::bedStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    fieldName_("voidfraction"),
    direction_(0, 1, 0),
    threshold_(0.8),
    surfaceFromTop_(false),
    nBins_(100),
    rangeGiven_(false),
    rangeMin_(0),
    rangeMax_(0),
    minValue_(0),
    maxValue_(0),
    meanValue_(0),
    bedHeight_(0),
    computed_(false)
{
    read(dict);
    writeFileHeader(file());
}


bool Foam::functionObjects::bedStatistics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    fieldName_ = dict.lookupOrDefault<word>("field", "voidfraction");

    // Upwards: given, else against gravity when the case defines g.
    if (dict.found("direction"))
    {
        direction_ = dict.get<vector>("direction");
    }
    else if (mesh_.time().foundObject<uniformDimensionedVectorField>("g"))
    {
        direction_ = -mesh_.time().lookupObject<uniformDimensionedVectorField>("g").value();
    }
    if (mag(direction_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "direction must be a non-zero vector, got " << direction_
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);

    threshold_ = dict.lookupOrDefault<scalar>("threshold", 0.8);
    if (threshold_ <= 0 || threshold_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "threshold must lie in (0, 1), got " << threshold_
            << exit(FatalIOError);
    }

    const word surface = dict.lookupOrDefault<word>("surface", "first");
    if (surface != "first" && surface != "top")
    {
        FatalIOErrorInFunction(dict)
            << "surface " << surface << " is not a bed surface rule; allowed: first, top"
            << exit(FatalIOError);
    }
    surfaceFromTop_ = (surface == "top");

    nBins_ = dict.lookupOrDefault<label>("nBins", 100);
    if (nBins_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "nBins must be at least 1, got " << nBins_
            << exit(FatalIOError);
    }

    rangeGiven_ = dict.found("heightRange");
    if (rangeGiven_)
    {
        const Vector2D<scalar> range = dict.get<Vector2D<scalar>>("heightRange");
        rangeMin_ = range.x();
        rangeMax_ = range.y();
        if (!(rangeMax_ > rangeMin_))
        {
            FatalIOErrorInFunction(dict)
                << "heightRange " << range << " must be (min max) with max > min"
                << exit(FatalIOError);
        }
    }

    return true;
}


bool Foam::functionObjects::bedStatistics::execute()
{
    // The solver's field if it has one registered; else (post-processing) the field
    // as written in the current time directory.
    computed_ = false;
    autoPtr<volScalarField> fromDisk;
    const volScalarField* fieldPtr = mesh_.findObject<volScalarField>(fieldName_);
    if (!fieldPtr)
    {
        IOobject io
        (
            fieldName_, mesh_.time().timeName(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (io.typeHeaderOk<volScalarField>(true))
        {
            fromDisk.reset(new volScalarField(io, mesh_));
            fieldPtr = fromDisk.get();
        }
    }
    if (!fieldPtr)
    {
        WarningInFunction
            << "No volScalarField " << fieldName_ << " at time "
            << mesh_.time().timeName() << "; nothing computed for " << name() << endl;
        return false;
    }
    const scalarField& eps = fieldPtr->primitiveField();
    const scalarField& V = mesh_.V();
    const scalarField height(mesh_.C().primitiveField() & direction_);

    // Global height range from the mesh points, so that bins agree across ranks.
    const scalarField pointHeight(mesh_.points() & direction_);
    const scalar hMin = rangeGiven_ ? rangeMin_ : returnReduce(gMin(pointHeight), minOp<scalar>());
    const scalar hMax = rangeGiven_ ? rangeMax_ : returnReduce(gMax(pointHeight), maxOp<scalar>());

    scalarList binVolume(nBins_, Zero);
    scalarList binGasVolume(nBins_, Zero);
    if
    (
        bfb_bed_profile_accumulate
        (
            eps.size(), height.cdata(), V.cdata(), eps.cdata(),
            hMin, hMax, nBins_, binVolume.data(), binGasVolume.data()
        ) != BFB_BED_OK
    )
    {
        FatalErrorInFunction
            << "Field " << fieldName_ << " holds non-finite values"
            << exit(FatalError);
    }
    Pstream::listCombineGather(binVolume, plusEqOp<scalar>());
    Pstream::listCombineScatter(binVolume);
    Pstream::listCombineGather(binGasVolume, plusEqOp<scalar>());
    Pstream::listCombineScatter(binGasVolume);

    if (surfaceFromTop_)
    {
        bfb_bed_surface_from_top
        (
            nBins_, hMin, hMax, binVolume.cdata(), binGasVolume.cdata(),
            threshold_, &bedHeight_
        );
    }
    else
    {
        bfb_bed_expansion_height
        (
            nBins_, hMin, hMax, binVolume.cdata(), binGasVolume.cdata(),
            threshold_, nullptr, &bedHeight_
        );
    }
    minValue_ = gMin(eps);
    maxValue_ = gMax(eps);
    meanValue_ = gSum(eps*V)/gSum(V);
    computed_ = true;

    Log << type() << " " << name() << ": bed height " << bedHeight_
        << " m, " << fieldName_ << " min/mean/max "
        << minValue_ << "/" << meanValue_ << "/" << maxValue_ << endl;

    return true;
}


bool Foam::functionObjects::bedStatistics::write()
{
    if (computed_ && Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << tab << minValue_ << tab << maxValue_
            << tab << meanValue_ << tab << bedHeight_ << endl;
    }
    return true;
}
