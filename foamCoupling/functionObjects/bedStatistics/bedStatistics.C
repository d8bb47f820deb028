#include "bedStatistics.H"
#include "bfbKeywordCheck.H"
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
    writeHeaderValue(os, "nBins", nBins_);
    writeHeaderValue(os, "direction", direction_);
    writeHeaderValue
    (
        os, "columns",
        string("bedHeight, H0, deltaH by the surface rule; bedHeightFirst, bedHeightTop by each rule")
    );
    writeCommented(os, "Time");
    writeTabbed(os, "min(" + fieldName_ + ")");
    writeTabbed(os, "max(" + fieldName_ + ")");
    writeTabbed(os, "volMean(" + fieldName_ + ")");
    writeTabbed(os, "bedHeight");
    writeTabbed(os, "bedHeightFirst");
    writeTabbed(os, "bedHeightTop");
    writeTabbed(os, "H0");
    writeTabbed(os, "deltaH");
    os  << endl;
}


Foam::label Foam::functionObjects::bedStatistics::cellRows() const
{
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    scalar extentSum = 0;
    forAll(cellPoints, celli)
    {
        scalar lo = GREAT, hi = -GREAT;
        for (const label pointi : cellPoints[celli])
        {
            const scalar h = points[pointi] & direction_;
            lo = min(lo, h);
            hi = max(hi, h);
        }
        extentSum += hi - lo;
    }
    const scalar nCells = returnReduce(scalar(mesh_.nCells()), sumOp<scalar>());
    const scalar meanExtent = returnReduce(extentSum, sumOp<scalar>())/max(nCells, scalar(1));
    const scalarField pointHeight(points & direction_);
    const scalar hMin = rangeGiven_ ? rangeMin_ : returnReduce(gMin(pointHeight), minOp<scalar>());
    const scalar hMax = rangeGiven_ ? rangeMax_ : returnReduce(gMax(pointHeight), maxOp<scalar>());
    return bfb_bed_profile_rows(hMin, hMax, meanExtent);
}


const Foam::volScalarField* Foam::functionObjects::bedStatistics::findField
(
    autoPtr<volScalarField>& fromDisk
) const
{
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
    return fieldPtr;
}


void Foam::functionObjects::bedStatistics::bedHeights
(
    const volScalarField& field,
    scalar& first,
    scalar& top
) const
{
    const scalarField& eps = field.primitiveField();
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

    bfb_bed_expansion_height
    (
        nBins_, hMin, hMax, binVolume.cdata(), binGasVolume.cdata(),
        threshold_, nullptr, &first
    );
    bfb_bed_surface_from_top
    (
        nBins_, hMin, hMax, binVolume.cdata(), binGasVolume.cdata(),
        threshold_, &top
    );
}


void Foam::functionObjects::bedStatistics::setSettledHeight
(
    const scalar first,
    const scalar top,
    const word& when
)
{
    H0First_ = first;
    H0Top_ = top;
    H0Set_ = true;
    setProperty("H0First", H0First_);
    setProperty("H0Top", H0Top_);
    Log << type() << " " << name() << ": H0 " << H0() << " m (surface "
        << word(surfaceFromTop_ ? "top" : "first") << "; first " << H0First_
        << " m, top " << H0Top_ << " m) from " << fieldName_ << " " << when << endl;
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
    nBins_(1),
    rangeGiven_(false),
    rangeMin_(0),
    rangeMax_(0),
    minValue_(0),
    maxValue_(0),
    meanValue_(0),
    bedHeight_(0),
    bedHeightFirst_(0),
    bedHeightTop_(0),
    computed_(false),
    H0First_(0),
    H0Top_(0),
    H0Set_(false)
{
    read(dict);
    writeFileHeader(file());

    // H0: kept from an earlier start of this run, else the field as the run starts
    // (a solver registers it: the initial bed).
    if (getProperty("H0First", H0First_) && getProperty("H0Top", H0Top_))
    {
        H0Set_ = true;
        Log << type() << " " << name << ": H0 " << H0() << " m from the state of the run" << endl;
    }
    else if (const volScalarField* fieldPtr = mesh_.findObject<volScalarField>(fieldName_))
    {
        scalar first, top;
        bedHeights(*fieldPtr, first, top);
        setSettledHeight(first, top, "at the start, time " + mesh_.time().timeName());
    }
}


bool Foam::functionObjects::bedStatistics::read(const dictionary& dict)
{
    bfb::checkKeywords
    (
        dict, dict, {"field", "direction", "threshold", "surface", "heightRange", "nBins"},
        bfb::functionObjectKeywords(), "bedStatistics " + name()
    );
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

    // Default: one section per cell row, as bfbBubbles' -bins
    nBins_ = dict.found("nBins") ? dict.get<label>("nBins") : cellRows();
    if (nBins_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "nBins must be at least 1, got " << nBins_
            << exit(FatalIOError);
    }

    return true;
}


bool Foam::functionObjects::bedStatistics::execute()
{
    // The solver's field if it has one registered; else (post-processing) the field
    // as written in the current time directory.
    computed_ = false;
    autoPtr<volScalarField> fromDisk;
    const volScalarField* fieldPtr = findField(fromDisk);
    if (!fieldPtr)
    {
        WarningInFunction
            << "No volScalarField " << fieldName_ << " at time "
            << mesh_.time().timeName() << "; nothing computed for " << name() << endl;
        return false;
    }
    const volScalarField& field = *fieldPtr;
    bedHeights(field, bedHeightFirst_, bedHeightTop_);
    bedHeight_ = surfaceFromTop_ ? bedHeightTop_ : bedHeightFirst_;
    if (!H0Set_)
    {
        setSettledHeight
        (
            bedHeightFirst_, bedHeightTop_,
            "at time " + mesh_.time().timeName() + ", the first evaluated"
        );
    }

    const scalarField& eps = field.primitiveField();
    minValue_ = gMin(eps);
    maxValue_ = gMax(eps);
    meanValue_ = gSum(eps*mesh_.V())/gSum(mesh_.V());
    computed_ = true;

    Log << type() << " " << name() << ": bed height " << bedHeight_
        << " m (first " << bedHeightFirst_ << ", top " << bedHeightTop_
        << "), deltaH " << bedHeight_ - H0() << " m, " << fieldName_ << " min/mean/max "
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
            << tab << meanValue_ << tab << bedHeight_
            << tab << bedHeightFirst_ << tab << bedHeightTop_
            << tab << H0() << tab << bedHeight_ - H0() << endl;
    }
    return true;
}
