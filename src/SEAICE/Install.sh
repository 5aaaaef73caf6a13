# Install/unInstall package files in a LAMMPS source tree (src/), as LAMMPS's own packages:
#   cd lammps/src && cp -r /path/to/seaice/src/SEAICE . && cd SEAICE && sh Install.sh 1
# mode = 0/1/2 for uninstall/install/update

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# the style table (seaice_styles.*) is for lmp_seaice and seaiceplugin.so only: an in-tree
# build finds the styles through their FixStyle/PairStyle/BondStyle macros
for file in *.cpp *.h; do
  case $file in
    seaice_styles.*) ;;
    *) test -f ${file} && action $file ;;
  esac
done
