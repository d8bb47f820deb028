// The heat rate each fvOption acting on the energy puts into the gas, W, at the solved
// state of the step: its term in the energy equation, sum_c (diag_c he_c - source_c) of
// its own matrix (fvMatrix: the term Sp he + Su is diag += Sp V, source -= Su V).  For
// the reaction (catalyticMethanation) that is -sum_i Hc_i S_i; for the front/back walls
// (frontBackWallHeat) h_v (T_w - T).  Needs he, alpha, rho and fvOptions in scope.
scalar reactionHeat = 0, frontBackHeat = 0, otherHeat = 0;
fv::optionList& heOptions = fvOptions;
forAll(heOptions, optioni)
{
    fv::option& source = heOptions[optioni];
    const label fieldi = source.applyToField(he.name());
    if (fieldi < 0 || !source.isActive()) continue;
    fvScalarMatrix S(he, dimEnergy/dimTime);
    source.addSup(alpha, rho, S, fieldi);
    const scalar Q = gSum(S.diag()*he.primitiveField() - S.source());
    if (source.type() == "catalyticMethanation") reactionHeat += Q;
    else if (source.type() == "frontBackWallHeat") frontBackHeat += Q;
    else otherHeat += Q;
}

