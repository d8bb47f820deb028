/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::bedStatistics

Group
    BFBcoupling function objects

Description
    Writes, per time step, the bed-averaged gas fraction, its extremes, and the bed
    expansion height from the section-mean gas fraction (Eq. (31) of the model
    paper): by default where it first reaches a threshold going up (0.8 in the
    paper); with "surface top", the lowest height above which it stays at or above
    the threshold, which is the surface of a bed lifted by a slug (bfbBubbles
    -bedSurface top).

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
        nBins           180;            // height sections (default 100)
        heightRange     (0.001 0.09);   // m, the sections' span (default: the mesh's);
                                        // start it at the distributor or the bed floor
        writeControl    timeStep;
    }
    \endverbatim

    In a solver it uses the registered field; under postProcess it reads the field
    from each time directory.

    Output: postProcessing/<name>/<startTime>/bedStatistics.dat with columns
    time, min, max and volume mean of the field, and the bed height (m).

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
        bool computed_;


    // Private Member Functions

        virtual void writeFileHeader(Ostream& os);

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
