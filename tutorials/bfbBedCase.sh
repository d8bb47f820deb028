# Shell functions shared by the bubbling-bed tutorials' Allrun scripts (methanationBFB,
# coldBFB); source it after setting: name (for messages), full (0|1), narrow (0|1), np, T0, Ug, dp,
# endTime and writeInterval (may be empty).  Each stage skips what is up to date.

# Open MPI refuses root unless told (CI containers run as root)
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# system/caseSettings: the case's numbers (tutorials/bfbCaseSettings.py).  A change of
# the geometry or of the particles invalidates the mesh and the settled bed; T0, U_g
# and the run's times do not (Table 3's cases 1-5 share one settled bed).
bfb_bed_keys="width height depth cellsX cellsY radius nParticles kn dtDem"
bfb_bed_signature()
{
    local k
    for k in $bfb_bed_keys; do sed -n "s/^$k *\([^;]*\);/$k \1/p" "$1"; done
}
bfb_case_settings()
{
    /usr/bin/python3 "$BFB_PROJECT_DIR/tutorials/bfbCaseSettings.py" --T0 "$T0" --Ug "$Ug" \
        --dp "$dp" $( [ "$full" = 1 ] && echo --full ) $( [ "${narrow:-0}" = 1 ] && echo --narrow ) \
        ${endTime:+--endTime "$endTime"} \
        ${writeInterval:+--writeInterval "$writeInterval"} > system/caseSettings.new
    if [ ! -f system/caseSettings ] \
        || [ "$(bfb_bed_signature system/caseSettings.new)" != "$(bfb_bed_signature system/caseSettings)" ]; then
        rm -f DEM/restart.settled constant/polyMesh/owner
    fi
    mv system/caseSettings.new system/caseSettings
}

bfb_get() { sed -n "s/^$1 *\([^;]*\);/\1/p" system/caseSettings; }

# -postOnly: T0, Ug and dp from the case's own system/caseSettings.  With -case given
# too (argument 1), its T0, U_g and d_p must be those the case ran with.
bfb_settings_as_run()
{
    if [ ! -f system/caseSettings ]; then
        echo "Allrun: -postOnly: no system/caseSettings in $(pwd): the case has not run" >&2
        exit 1
    fi
    local T0r Ugr dpr
    T0r=$(bfb_get T0); Ugr=$(bfb_get Ug)
    dpr=$(/usr/bin/python3 -c "print(repr(2 * float('$(bfb_get radius)')))")
    if [ "${1:-0}" = 1 ] && ! /usr/bin/python3 -c "import sys; a = [float(x) for x in sys.argv[1:]]; sys.exit(0 if all(abs(a[i] - a[i + 3]) <= 1e-9 * abs(a[i + 3]) for i in range(3)) else 1)" "$T0" "$Ug" "$dp" "$T0r" "$Ugr" "$dpr"; then
        echo "Allrun: -postOnly -case: the case ran with T0 $T0r K, U_g $Ugr m/s, d_p $dpr m (system/caseSettings), not those of the -case given (T0 $T0 K, U_g $Ug m/s, d_p $dp m); drop -case" >&2
        exit 1
    fi
    T0=$T0r Ug=$Ugr dp=$dpr
}

# The properties of the paper's feed, CO:H2:Ar = 0.2:0.6:0.2 by mole, at T0 and the outlet's
# 1 atm (Table 2), from libbfbchem, never typed by hand: bfb_feed_gas [bfbChem options]
bfb_feed_gas() { bfbChem transport -T "$T0" -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 "$@"; }
# The feed as one gas of constant properties: constant/gasProperties, #include'd by
# constant/thermophysicalProperties (coldBFB)
bfb_gas_properties() { bfb_feed_gas --foam --output constant/gasProperties; }

# blockMesh, then the bed poured and settled by LIGGGHTS (DEM/in.settle)
bfb_mesh_and_bed()
{
    [ -f constant/polyMesh/owner ] || blockMesh > log.blockMesh 2>&1
    if [ ! -f DEM/restart.settled ]; then
        echo "$name: settling the bed (log.settle)"
        local settle=(liggghtsBFB -in DEM/in.settle -log log.settle)
        local v
        for v in width height depth radius nParticles kn dtDem; do
            settle+=(-var "$v" "$(bfb_get $v)")
        done
        # The full bed's particles fall from up to 36 mm (the pour region is three bed
        # heights): 0.086 s in free fall, so 0.06 s left 29% of them still moving faster
        # than 1 cm/s; 0.12 s as tutorials/settlingBed -full.  The narrow variant's bed is
        # as high.
        settle+=(-var settleTime "$( [ "$full" = 1 ] || [ "${narrow:-0}" = 1 ] && echo 0.12 || echo 0.05 )")
        # The full variant pours at k_n/10 (3.2 times the step) and relaxes for its last
        # 5 ms at k_n: 7.1e5 steps for 0.12 s instead of 2.1e6, the same bed within its
        # spread (ctest tutorial_contact_switch_soft; a pour at k_n/100 packs denser).
        # The quick variant's k_n is soft already.
        if [ "$full" = 1 ]; then
            settle+=(-var settleKn "$(awk -v kn="$(bfb_get kn)" 'BEGIN { print kn / 10 }')" -var relaxTime 0.005)
        fi
        [ "$np" -gt 1 ] && settle=(mpirun --oversubscribe -np "$np" "${settle[@]}")
        "${settle[@]}" > log.settle.screen
    fi
}

# system/decomposeParDict for np ranks: split across x only, as LIGGGHTS's
# 'processors * 1 1' (the bed lies at the bottom, so a split in y would leave ranks idle)
bfb_decompose_dict()
{
    echo "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }"
    echo "// written by the tutorial's Allrun (tutorials/bfbBedCase.sh) for $1 ranks"
    echo "numberOfSubdomains $1;"
    echo "method          simple;"
    echo "coeffs"
    echo "{"
    echo "    n ($1 1 1);"
    echo "}"
}

# The variant's name, for messages
bfb_variant() { [ "$full" = 1 ] && echo full || { [ "${narrow:-0}" = 1 ] && echo narrow || echo quick; }; }

# The coupled run from time 0 (serial, or decomposed on np ranks and reconstructed)
# With resume=1 a case that has a complete written time after 0 (bfbLatestTime) goes on
# from it, on the ranks it was decomposed for, instead of starting over; its logs of
# earlier runs are kept as log.bfbReactingDEMFoam.<n>.
bfb_run_coupled()
{
    local from=0
    if [ "${resume:-0}" = 1 ] && [ -d 0 ]; then
        from=$(bfbLatestTime -case . 2>/dev/null || echo 0)
    fi
    if [ "$from" != 0 ]; then
        local parts
        parts=$(ls -d processor[0-9]* 2>/dev/null | wc -l)
        # serial: no processor folders; parallel: one per rank
        if { [ "$np" -gt 1 ] && [ "$parts" != "$np" ]; } || { [ "$np" = 1 ] && [ "$parts" != 0 ]; }; then
            echo "$name: cannot resume from t = $from on $np rank(s): the case ran on $( [ "$parts" = 0 ] && echo 1 || echo "$parts")" >&2
            return 1
        fi
        local n=1
        while [ -e "log.bfbReactingDEMFoam.$n" ]; do n=$((n + 1)); done
        [ -f log.bfbReactingDEMFoam ] && mv log.bfbReactingDEMFoam "log.bfbReactingDEMFoam.$n"
        echo "$name: resuming bfbReactingDEMFoam from t = $from (log.bfbReactingDEMFoam)"
    else
        rm -rf 0 [1-9]* 0.[0-9]* processor* incompleteTimes postProcessing DEM/restart.[0-9]*
        cp -r 0.orig 0
        echo "$name: running bfbReactingDEMFoam (log.bfbReactingDEMFoam)"
    fi
    if [ "$np" -gt 1 ]; then
        if [ "$from" = 0 ]; then
            bfb_decompose_dict "$np" > system/decomposeParDict
            decomposePar -force > log.decomposePar 2>&1
        fi
        mpirun --oversubscribe -np "$np" bfbReactingDEMFoam -parallel > log.bfbReactingDEMFoam 2>&1
        # all times: -newTimes would skip the time folders that already hold particles.h5
        reconstructPar > log.reconstructPar 2>&1
    else
        bfbReactingDEMFoam > log.bfbReactingDEMFoam 2>&1
    fi
    grep -h "^ExecutionTime" log.bfbReactingDEMFoam | tail -1
}

# The written times of a run that stopped (killed, or between sessions) as one case: later
# incomplete times moved to incompleteTimes/ (bfbLatestTime), the others reconstructed when
# the case ran in parallel
bfb_reconstruct_complete()
{
    bfbLatestTime -case . -quarantine > /dev/null
    if [ -d processor0 ]; then
        reconstructPar > log.reconstructPar 2>&1
    fi
}

# Bubbles and phases of the written times, with their plots (bfbBubbles -plot,
# postProcessing/bubbles/).  Cells sharing a point are neighbours (the paper's Fig. 1).
# The correlations' gas is the feed at T0 (libbfbchem; feed: CO:H2:Ar = 0.2:0.6:0.2 by
# mole in both tutorials).  H_bed by 'top' as bedStatistics' surface (README.md: slugs),
# both rules written; H_0 is bedStatistics' H0, the settled bed as the run started.
# Pictures of the bed (bfbSnapshots): the latest time's figures with bfbBubbles's bubbles
# outlined, and an animation of at most about 100 frames over the written times.
bfb_snapshots()
{
    local bubbles="" n every
    [ -f postProcessing/bubbles/bubbles.h5 ] && bubbles=-bubbles
    n=$(ls -d [0-9]* 2>/dev/null | wc -l)
    every=$(( (n + 99) / 100 )); [ "$every" -ge 1 ] || every=1
    bfbSnapshots -case . -latestTime $bubbles -animate -every "$every" > log.bfbSnapshots 2>&1 \
        || echo "$name: bfbSnapshots failed (log.bfbSnapshots)" >&2
}

bfb_bubbles()
{
    local bed H0=""
    for bed in postProcessing/bed/*/bedStatistics.dat; do
        [ -f "$bed" ] && H0=$(awk '!/^#/ && NF >= 9 { print $8; exit }' "$bed")
        break
    done
    bfbBubbles -case . -noZero -vertexConnectivity -U "$Ug" -dp "$dp" -rhop 1680 \
        -T0 "$T0" -feed "${feed:-CO=0.2,H2=0.6,Ar=0.2}" -bedSurface top ${H0:+-H0 "$H0"} \
        -plot > log.bfbBubbles 2>&1 \
        || echo "$name: bfbBubbles failed (log.bfbBubbles)" >&2
}
