// Numbers in the page's text as the C++ writer writes them (fixed_decimals,
// format/number_text): fixed decimals, and "0.00" rather than "-0.00" for a
// value that rounds to zero. The page's first script: the others use it.
window.mapfkcFixed = function (value, digits) {
  var text = value.toFixed(digits);
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
};
