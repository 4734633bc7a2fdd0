# Shared by scripts/build-unity-plugin.sh (the in-tree package of unity-sample/) and
# scripts/build-unity-package.sh (the UPM tarball and the upm branch): the files the package
# gets from elsewhere in the repository, each with a .meta whose GUID is derived from the file's
# path in the package, so every build gives the same GUIDs and Unity's references survive updates.
# Source it from the repository root.

UNITY_PACKAGE_NAME=com.cinecam.camera
UNITY_PACKAGE_SRC=unity-sample/Packages/$UNITY_PACKAGE_NAME

unity_guid() {  # unity_guid PATH_IN_PACKAGE: 32 hex digits, the same for the same path
  printf '%s' "cinecam-unity:$UNITY_PACKAGE_NAME/$1" | md5sum | cut -c1-32
}

unity_meta() {  # unity_meta PACKAGE_DIR PATH_IN_PACKAGE: writes PATH.meta for a file or folder unless present
  local pkg=$1 rel=$2 guid
  [ -e "$pkg/$rel.meta" ] && return 0
  guid=$(unity_guid "$rel")
  if [ -d "$pkg/$rel" ]; then
    printf 'fileFormatVersion: 2\nguid: %s\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n' "$guid"
  else
    case "$rel" in
      *.cs) printf 'fileFormatVersion: 2\nguid: %s\nMonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n' "$guid" ;;
      *) printf 'fileFormatVersion: 2\nguid: %s\nTextScriptImporter:\n  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n' "$guid" ;;
    esac
  fi > "$pkg/$rel.meta"
}

unity_copy_bindings() {  # unity_copy_bindings PACKAGE_DIR: the C# bindings into Runtime/Bindings
  local pkg=$1 f
  rm -rf "$pkg/Runtime/Bindings" "$pkg/Runtime/Bindings.meta"
  mkdir -p "$pkg/Runtime/Bindings"
  cp bindings/csharp/src/*.cs "$pkg/Runtime/Bindings/"
  unity_meta "$pkg" Runtime/Bindings
  for f in "$pkg"/Runtime/Bindings/*.cs; do unity_meta "$pkg" "Runtime/Bindings/$(basename "$f")"; done
}

unity_copy_sample_take() {  # unity_copy_sample_take PACKAGE_DIR: the example take into the sample
  local pkg=$1 takes=Samples~/SampleScene/Takes
  rm -rf "${pkg:?}/$takes" "$pkg/$takes.meta"
  mkdir -p "$pkg/$takes"
  cp examples/standing_talk.json "$pkg/$takes/"
  unity_meta "$pkg" "$takes"
  unity_meta "$pkg" "$takes/standing_talk.json"
}
