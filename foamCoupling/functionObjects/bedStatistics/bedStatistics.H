/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::bedStatistics

Group
    BFBcoupling function objects

Description
    Writes, per time step, the bed-averaged gas fraction, its extremes, and the bed
    expansion height from the section-mean gas fraction (Eq. (31) of the model
    paper) by both rules: "first", where it first reaches a threshold going up (0.8
    in the paper), and "top", the lowest height above which it stays at or above the
    threshold, which is the surface of a bed lifted by a slug (bfbBubbles
    -bedSurface top).  The "surface" entry picks the rule of the bedHeight column.

    H0 is the settled bed's height by the same rule: in a solver run, from the field
    when the function object starts (the initial bed, e.g. the settled particles of
    the coupling), kept over restarts in the function object's state
    (uniform/functionObjects/functionObjectProperties); under postProcess, from the
    first time it evaluates unless that state holds it.  deltaH = bedHeight - H0.

Usage
    \verbatim
    bed
    {
        type            bedStatistics;
        libs            ("libbfbFunctionObjects.so");
        field           voidfraction;   // gas fraction field (default)
        direction       (0 1 0);        // upwards (default: minus gravity if set, else y)
        threshold       0.8;            // bed surface (default 0.8; 0 < threshold < 1)
        surface         first;          // first (default) | top
        nBins           180;            // height sections (default: one per cell row)
        heightRange     (0.001 0.09);   // m, the sections' span (default: the mesh's);
                                        // start it at the distributor or the bed floor
        writeControl    timeStep;
    }
    \endverbatim

    In a solver it uses the registered field; under postProcess it reads the field
    from each time directory.

    Output: postProcessing/<name>/<startTime>/bedStatistics.dat with columns
    time, min, max and volume mean of the field, bedHeight (m, by the "surface"
    rule), bedHeightFirst and bedHeightTop (m, by each rule), H0 and deltaH (m, by
    the "surface" rule).

SourceFiles
    bedStatistics.C
    (the computation, in C: physics/src/bfbBedProfile.c of libbfbphysics, which
    bfbBubbles links too)
\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedStatistics_H
#define functionObjects_bedStatistics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "vector.H"
#include "volFieldsFwd.H"

namespace Foam
{
namespace functionObjects
{

class bedStatistics
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        word fieldName_;
        vector direction_;
        scalar threshold_;

        //- Bed surface rule: false = first crossing going up, true = from the top
        bool surfaceFromTop_;
        label nBins_;
        bool rangeGiven_;
        scalar rangeMin_, rangeMax_;  // m

        // Last computed values
        scalar minValue_, maxValue_, meanValue_, bedHeight_;
        scalar bedHeightFirst_, bedHeightTop_;  // m, by each rule
        bool computed_;

        //- Settled bed height by each rule (m), and whether it is known
        scalar H0First_, H0Top_;
        bool H0Set_;


    // Private Member Functions

        virtual void writeFileHeader(Ostream& os);

        //- One height section per cell row (mean cell extent along direction_)
        label cellRows() const;

        //- The registered field, else the one of the current time directory
        //  (held by fromDisk); nullptr if neither exists
        const volScalarField* findField(autoPtr<volScalarField>& fromDisk) const;

        //- Bed expansion height of the field by the "first" and "top" rules, m
        void bedHeights(const volScalarField& field, scalar& first, scalar& top) const;

        //- Records H0 (first, top) and stores it in the function object's state
        void setSettledHeight(scalar first, scalar top, const word& when);

        //- H0 by the selected rule
        scalar H0() const { return surfaceFromTop_ ? H0Top_ : H0First_; }

        bedStatistics(const bedStatistics&) = delete;
        void operator=(const bedStatistics&) = delete;


public:

    TypeName("bedStatistics");

    bedStatistics(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~bedStatistics() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();

    //- Bed expansion height of the last execute(), m
    scalar bedHeight() const { return bedHeight_; }
};

} // End namespace functionObjects
} // End namespace Foam

#endif
