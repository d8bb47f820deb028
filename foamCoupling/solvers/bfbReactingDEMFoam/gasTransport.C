#include "gasTransport.H"

Foam::bfb::gasTransport::gasTransport(const basicSpecieMixture& composition)
:
    composition_(composition),
    chem_(nullptr),
    toChem_(composition.species().size(), -1)
{
    if (bfbchem_create(&chem_, nullptr, nullptr, nullptr) != BFBCHEM_SUCCESS)
    {
        FatalErrorInFunction
            << "libbfbchem: " << bfbchem_last_error(nullptr) << exit(FatalError);
    }
    if (composition.species().size() != BFBCHEM_NSP)
    {
        FatalErrorInFunction
            << "the gas has species " << composition.species() << "; the methanation "
            << "chemistry needs exactly CO H2 CH4 H2O CO2 AR" << exit(FatalError);
    }
    forAll(composition.species(), i)
    {
        const int k = bfbchem_species_index(composition.species()[i].c_str());
        if (k < 0)
        {
            FatalErrorInFunction
                << "specie " << composition.species()[i] << " is not one of CO H2 CH4 H2O "
                << "CO2 AR (libbfbchem)" << exit(FatalError);
        }
        toChem_[i] = k;
    }
}


Foam::bfb::gasTransport::~gasTransport()
{
    bfbchem_free(chem_);
}


void Foam::bfb::gasTransport::correct
(
    const volScalarField& T,
    const volScalarField& p,
    volScalarField& mu,
    volScalarField& kappa,
    PtrList<volScalarField>& D
) const
{
    const PtrList<volScalarField>& Y = composition_.Y();
    const label nSp = Y.size();

    // One evaluation per cell or boundary face: Yc in OpenFOAM's specie order
    double Yc[BFBCHEM_NSP], Dc[BFBCHEM_NSP];
    auto evaluate = [&](scalar Tc, scalar pc, scalar& muc, scalar& kappac)
    {
        double Ych[BFBCHEM_NSP] = {0}, X[BFBCHEM_NSP];
        double sum = 0;
        for (label i = 0; i < nSp; ++i)
        {
            Ych[toChem_[i]] = max(Yc[i], 0.0);
            sum += Ych[toChem_[i]];
        }
        for (double& y : Ych) y /= max(sum, VSMALL);
        bfbchem_Y_to_X(chem_, Ych, X);
        bfbchem_props_t props;
        const int status = bfbchem_mixture_props(chem_, Tc, pc, X, &props);
        if (status != BFBCHEM_SUCCESS)
        {
            FatalErrorInFunction
                << "mixture transport at T = " << Tc << " K, p = " << pc << " Pa: "
                << bfbchem_last_error(chem_) << exit(FatalError);
        }
        muc = props.mu_Pa_s;
        kappac = props.lambda_W_mK;
        for (label i = 0; i < nSp; ++i) Dc[i] = props.D_m2_s[toChem_[i]];
    };

    forAll(T, celli)
    {
        for (label i = 0; i < nSp; ++i) Yc[i] = Y[i][celli];
        evaluate(T[celli], p[celli], mu[celli], kappa[celli]);
        for (label i = 0; i < nSp; ++i) D[i][celli] = Dc[i];
    }
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        const fvPatchScalarField& pp = p.boundaryField()[patchi];
        fvPatchScalarField& mup = mu.boundaryFieldRef()[patchi];
        fvPatchScalarField& kp = kappa.boundaryFieldRef()[patchi];
        forAll(Tp, facei)
        {
            for (label i = 0; i < nSp; ++i) Yc[i] = Y[i].boundaryField()[patchi][facei];
            evaluate(Tp[facei], pp[facei], mup[facei], kp[facei]);
            for (label i = 0; i < nSp; ++i) D[i].boundaryFieldRef()[patchi][facei] = Dc[i];
        }
    }
}
